#include "ipopt_half_step_nlp.hpp"

#include <cmath>

namespace duo::planner::internal {

IpoptHalfStepNlp::IpoptHalfStepNlp(HalfStepProblem& problem, std::function<bool()> should_stop,
                                   std::function<void(int, double)> on_iteration)
    : problem_(problem),
      should_stop_(std::move(should_stop)),
      on_iteration_(std::move(on_iteration)) {}

void IpoptHalfStepNlp::load(const Ipopt::Number* x, bool new_x) {
  if (new_x) problem_.set_variables(x);
}

bool IpoptHalfStepNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = problem_.num_variables();
  m = problem_.num_constraints();
  nnz_jac_g = problem_.jacobian_nonzeros();
  nnz_h_lag = problem_.hessian_nonzeros();
  index_style = C_STYLE;
  return true;
}

bool IpoptHalfStepNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                       Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (Ipopt::Index k = 0; k < n; ++k) {
    x_l[k] = -2e19;  // points are kept in the map by the clearance rows, not by bounds
    x_u[k] = 2e19;
  }
  problem_.constraint_bounds(g_l, g_u);
  return true;
}

bool IpoptHalfStepNlp::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z,
                                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                                          bool init_lambda, Ipopt::Number*) {
  // Warm start from the current path only (primal); multipliers start fresh each half-step.
  if (init_z || init_lambda) return false;
  if (init_x) problem_.get_variables(x);
  return true;
}

bool IpoptHalfStepNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                              Ipopt::Number& obj_value) {
  load(x, new_x);
  obj_value = problem_.objective();
  return std::isfinite(obj_value);
}

bool IpoptHalfStepNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                                   Ipopt::Number* grad_f) {
  load(x, new_x);
  problem_.objective_gradient(grad_f);
  return true;
}

bool IpoptHalfStepNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                              Ipopt::Number* g) {
  load(x, new_x);
  problem_.constraint_values(g);
  return true;
}

bool IpoptHalfStepNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                                  Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                  Ipopt::Number* values) {
  if (values == nullptr) {
    problem_.jacobian_structure(iRow, jCol);
    return true;
  }
  load(x, new_x);
  problem_.jacobian_values(values);
  return true;
}

bool IpoptHalfStepNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                              Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number* lambda,
                              bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                              Ipopt::Number* values) {
  if (values == nullptr) {
    problem_.hessian_structure(iRow, jCol);
    return true;
  }
  load(x, new_x);
  problem_.hessian_values(obj_factor, lambda, values);
  return true;
}

void IpoptHalfStepNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n,
                                         const Ipopt::Number* x, const Ipopt::Number*,
                                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                                         const Ipopt::Number*, Ipopt::Number,
                                         const Ipopt::IpoptData*,
                                         Ipopt::IpoptCalculatedQuantities*) {
  solution_.assign(x, x + n);
  has_solution_ = true;
}

bool IpoptHalfStepNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter,
                                             Ipopt::Number obj_value, Ipopt::Number,
                                             Ipopt::Number inf_du, Ipopt::Number, Ipopt::Number,
                                             Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                             Ipopt::Index, const Ipopt::IpoptData*,
                                             Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  inf_du_ = inf_du;
  if (on_iteration_) on_iteration_(iter, obj_value);
  if (should_stop_ && should_stop_()) {
    stopped_ = true;
    return false;
  }
  return true;
}

}  // namespace duo::planner::internal
