#pragma once
// Runs Ipopt on one half-step (internal). The linear solver is ours by default (the KKT
// LDL^T of planner_service/kkt), which keeps no global state, so half-steps of different
// plans solve at once; Debian's MUMPS, selectable for comparison, keeps global state and
// so solves one at a time behind a process-wide mutex.

#include <functional>
#include <string>

#include "duo/planner/request.hpp"
#include "half_step_problem.hpp"

namespace duo::planner::internal {

struct IpoptSettings {
  int max_iterations{200};
  // Ipopt's scaled optimality error. Algorithm 1 runs several half-steps, so each one need
  // not be polished: 1e-2 is reached in 12-70 iterations, and costs agree to 0.1 %.
  double tolerance{1e-2};
  double acceptable_tolerance{1e-1};
  double constraint_tolerance{1e-6};  // absolute, in constraint units
  LinearSolver linear_solver{LinearSolver::kLdlt};
};

struct HalfStepOutcome {
  enum class Status { kSolved, kAcceptable, kNotConverged, kStopped, kFailed };
  Status status{Status::kFailed};
  int iterations{0};
  std::string message;  // Ipopt's status, for logs and error messages
  // Ipopt's scaled dual infeasibility at its last iterate (its intermediate callback); zero
  // when it ran no iteration. The primal side is measured on the problem itself.
  double dual_infeasibility{0.0};
};

//! Solves from the problem's current point and leaves the problem at Ipopt's final point
//! (whatever its status, so the caller can judge it).
HalfStepOutcome solve_half_step(HalfStepProblem& problem, const IpoptSettings& settings,
                                const std::function<bool()>& should_stop,
                                const std::function<void(int, double)>& on_iteration);

}  // namespace duo::planner::internal
