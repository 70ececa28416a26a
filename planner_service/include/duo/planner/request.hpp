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
};

//! The largest limits a planner takes (docs/planner.md): an hour of planning, and threads
//! for a big machine; N is bounded by core::kMaxPoints.
inline constexpr double kMaxPlanningTime = 3600;  // [s]
inline constexpr int kMaxThreads = 256;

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
};

}  // namespace duo::planner
