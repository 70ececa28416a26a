#pragma once
// The Ipopt TNLP adapter of one half-step (internal: Ipopt types never leave src/).
// It forwards every callback to HalfStepProblem, keeps the best iterate, and polls the
// caller's stop request (cancellation, time limit) from Ipopt's intermediate callback.

#include <coin/IpTNLP.hpp>
#include <functional>
#include <vector>

#include "half_step_problem.hpp"

namespace duo::planner::internal {

class IpoptHalfStepNlp : public Ipopt::TNLP {
 public:
  //! `should_stop` is polled once per Ipopt iteration; `on_iteration(iter, objective)` too.
  IpoptHalfStepNlp(HalfStepProblem& problem, std::function<bool()> should_stop,
                   std::function<void(int, double)> on_iteration);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  //! The final point Ipopt reported (finalize_solution), and whether it reported one.
  const std::vector<double>& solution() const { return solution_; }
  bool has_solution() const { return has_solution_; }
  bool stopped_by_caller() const { return stopped_; }
  int iterations() const { return iterations_; }
  //! Of the last iteration Ipopt reported: inf_du (scaled).
  double dual_infeasibility() const { return inf_du_; }

 private:
  void load(const Ipopt::Number* x, bool new_x);

  HalfStepProblem& problem_;
  std::function<bool()> should_stop_;
  std::function<void(int, double)> on_iteration_;
  std::vector<double> solution_;
  bool has_solution_{false};
  bool stopped_{false};
  int iterations_{0};
  double inf_du_{0.0};
};

}  // namespace duo::planner::internal
