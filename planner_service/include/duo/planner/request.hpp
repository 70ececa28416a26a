#pragma once
// What a caller (the `duo plan` command, later the planning service) hands the planner
// besides the scenario: progress reporting, cancellation and limits. Value types.

#include <functional>
#include <string>

namespace duo::planner {

enum class Stage { kCenterline, kBaseline, kOptimize, kNetSearch, kCheck };
const char* to_string(Stage s);  // "centerline" | "baseline" | "optimize" | "net_search" | "check"

//! One progress report. `iteration` counts Ipopt iterations within the current plan (all
//! half-steps together); `cost` is the current half-step's objective (Eq. 10 terms of the
//! robot being optimised) or, for kNetSearch, the total cost of the length just tried.
struct Progress {
  Stage stage{Stage::kCenterline};
  int iteration{0};
  double cost{0.0};
  double elapsed_s{0.0};   // since plan() started
  double net_length{0.0};  // the length being planned for [m]
  // Algorithm 1 at this length so far: half-steps done, how many of them converged.
  int half_steps{0};
  int converged{0};
};

//! The largest limits a planner takes (docs/planner.md): an hour of planning, and threads
//! for a big machine; N is bounded by core::kMaxPoints.
inline constexpr double kMaxPlanningTime = 3600;  // [s]
inline constexpr int kMaxThreads = 256;

//! Why plan() returned status error, typed, so that a caller maps it onto its own codes in
//! one place (the planning service's error_code). kNone for ok and infeasible plans.
enum class PlanFailure {
  kNone,
  kBadLimits,      // PlanLimits out of range: the caller's request, not the scenario
  kNoPath,         // a leg of the centerline, or no net length in the range, could be planned
  kTooManyPoints,  // the path needs more points than limits.max_N
  kTimeLimit,      // limits.max_planning_time_s ran out
  kCancelled,      // is_cancelled() turned true
  kInternal,       // anything else that stopped a stage: a bug to report
};
const char* to_string(PlanFailure f);  // "none" | "bad_limits" | "no_path" | ...

//! "half-steps 8, converged 6, iterations 310": a progress report's Algorithm 1 so far.
std::string half_step_progress(const Progress& p);

//! The linear solver under Ipopt (docs/planner.md, "The linear solver"): ours, an LDL^T
//! for the KKT systems of a half-step, or Debian's MUMPS, kept for comparison.
enum class LinearSolver { kLdlt, kMumps };
const char* to_string(LinearSolver s);  // "ldlt" | "mumps"

struct PlanLimits {
  double max_planning_time_s{300.0};  // the whole plan(), net search included (the paper: 180 s)
  int max_N{2000};                    // refuse (status error) a scenario needing more points
  int max_threads{0};                 // net search workers; 0 = the machine's core count
  void validate() const;              // throws std::invalid_argument naming the field
};

struct PlanRequestOptions {
  //! Called from the planning threads, never two calls at once; must not block for long.
  std::function<void(const Progress&)> on_progress;
  //! Polled often (every Ipopt iteration); returning true makes plan() return status error
  //! with message "cancelled". Must be thread-safe.
  std::function<bool()> is_cancelled;
  PlanLimits limits;
  LinearSolver linear_solver{LinearSolver::kLdlt};
};

}  // namespace duo::planner
