#include "ipopt_solver.hpp"

#include <coin/PardisoLoader.h>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpJournalist.hpp>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

#include "duo/common/log.hpp"
#include "ipopt_half_step_nlp.hpp"
#include "pardiso_abi.hpp"

namespace duo::planner::internal {
namespace {

// MUMPS 5 (sequential) keeps its state in Fortran module variables: one solve at a time.
std::mutex& mumps_mutex() {
  static std::mutex m;
  return m;
}

// Points Ipopt's linear solver "pardiso" at our KKT LDL^T (planner_service/kkt), once per
// process; throws with the loader's reason when that fails (a broken installation).
void load_kkt_ldlt() {
  static std::once_flag once;
  static int rc = 0;
  static char reason[256] = {};
  std::call_once(once, [] {
    // Calling into the library first keeps it linked, so that Ipopt's dlopen of its
    // SONAME finds this copy.
    if (duo_kkt_ldlt_abi_version() != kKktLdltAbiVersion) {
      rc = 1;
      std::snprintf(reason, sizeof reason, "libpardiso.so is not TetherDuo's KKT solver");
      return;
    }
    rc = LSL_loadPardisoLib(nullptr, reason, sizeof reason);
  });
  if (rc != 0) throw std::runtime_error(std::string("linear solver ldlt: ") + reason);
}

// Ipopt's own messages go to the planner's spdlog logger (errors and warnings only: the
// console journal is never created, and print_level 0 silences the rest).
class SpdlogJournal : public Ipopt::Journal {
 public:
  SpdlogJournal() : Ipopt::Journal("spdlog", Ipopt::J_WARNING) {}

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel level, const char* str) override {
    emit(level, str);
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel level, const char* fmt,
                  va_list ap) override {
    char buffer[1024];
    std::vsnprintf(buffer, sizeof buffer, fmt, ap);
    emit(level, buffer);
  }
  void FlushBufferImpl() override {}

 private:
  static void emit(Ipopt::EJournalLevel level, std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    if (text.empty()) return;
    auto log = duo::log::get("planner");
    if (level <= Ipopt::J_ERROR)
      log->error("ipopt: {}", text);
    else
      log->debug("ipopt: {}", text);
  }
};

const char* describe(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "solved";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "search direction too small";
    case Ipopt::Diverging_Iterates:
      return "diverging iterates";
    case Ipopt::User_Requested_Stop:
      return "stopped on request";
    case Ipopt::Feasible_Point_Found:
      return "feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "maximum iterations exceeded";
    case Ipopt::Restoration_Failed:
      return "restoration failed";
    case Ipopt::Error_In_Step_Computation:
      return "error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "maximum CPU time exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "not enough degrees of freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "invalid problem definition";
    case Ipopt::Invalid_Option:
      return "invalid option";
    case Ipopt::Invalid_Number_Detected:
      return "invalid number detected";
    default:
      return "internal error";
  }
}

}  // namespace

HalfStepOutcome solve_half_step(HalfStepProblem& problem, const IpoptSettings& settings,
                                const std::function<bool()>& should_stop,
                                const std::function<void(int, double)>& on_iteration) {
  std::vector<double> start(static_cast<std::size_t>(problem.num_variables()));
  problem.get_variables(start.data());
  Ipopt::SmartPtr<IpoptHalfStepNlp> nlp = new IpoptHalfStepNlp(problem, should_stop, on_iteration);
  HalfStepOutcome out;
  Ipopt::ApplicationReturnStatus status;
  {
    const bool ldlt = settings.linear_solver == LinearSolver::kLdlt;
    if (ldlt) load_kkt_ldlt();
    std::unique_lock lock(mumps_mutex(), std::defer_lock);
    if (!ldlt) lock.lock();
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
    app->Jnlst()->AddJournal(new SpdlogJournal());
    auto opts = app->Options();
    opts->SetIntegerValue("print_level", 0);
    opts->SetStringValue("sb", "yes");
    opts->SetIntegerValue("max_iter", settings.max_iterations);
    opts->SetNumericValue("tol", settings.tolerance);
    opts->SetNumericValue("acceptable_tol", settings.acceptable_tolerance);
    opts->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
    opts->SetNumericValue("acceptable_constr_viol_tol", 10 * settings.constraint_tolerance);
    // Monotone barrier from a small mu: each half-step starts at the previous optimum, so the
    // adaptive strategy's large initial barrier only pushes it away again (measured: it
    // hits max_iter where monotone converges in 15-70 iterations).
    opts->SetStringValue("mu_strategy", "monotone");
    opts->SetNumericValue("mu_init", 1e-3);
    opts->SetIntegerValue("acceptable_iter", 3);
    // Warm start: the previous half-step's path is close to optimal; do not push it far
    // into the interior of the inequality bounds.
    opts->SetNumericValue("bound_push", 1e-6);
    opts->SetNumericValue("bound_frac", 1e-6);
    opts->SetStringValue("hessian_approximation", "exact");
    opts->SetStringValue("linear_solver", ldlt ? "pardiso" : "mumps");
    status = app->Initialize("");  // no options file: a stray ipopt.opt must not change a plan
    if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  }
  out.iterations = nlp->iterations();
  out.dual_infeasibility = nlp->dual_infeasibility();
  out.message = describe(status);
  if (nlp->has_solution())
    problem.set_variables(nlp->solution().data());
  else
    problem.set_variables(start.data());
  switch (status) {
    case Ipopt::Solve_Succeeded:
      out.status = HalfStepOutcome::Status::kSolved;
      break;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      out.status = HalfStepOutcome::Status::kAcceptable;
      break;
    case Ipopt::User_Requested_Stop:
      out.status = HalfStepOutcome::Status::kStopped;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::Restoration_Failed:
    case Ipopt::Infeasible_Problem_Detected:
      out.status = HalfStepOutcome::Status::kNotConverged;
      break;
    default:
      out.status = HalfStepOutcome::Status::kFailed;
      break;
  }
  return out;
}

}  // namespace duo::planner::internal
