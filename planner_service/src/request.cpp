#include "duo/planner/request.hpp"

#include <cmath>
#include <stdexcept>

#include "duo/common/input.hpp"
#include "duo/core/scenario.hpp"

namespace duo::planner {

const char* to_string(Stage s) {
  switch (s) {
    case Stage::kCenterline:
      return "centerline";
    case Stage::kBaseline:
      return "baseline";
    case Stage::kOptimize:
      return "optimize";
    case Stage::kNetSearch:
      return "net_search";
    case Stage::kCheck:
      return "check";
  }
  return "unknown";
}

const char* to_string(PlanFailure f) {
  switch (f) {
    case PlanFailure::kNone:
      return "none";
    case PlanFailure::kBadLimits:
      return "bad_limits";
    case PlanFailure::kNoPath:
      return "no_path";
    case PlanFailure::kTooManyPoints:
      return "too_many_points";
    case PlanFailure::kTimeLimit:
      return "time_limit";
    case PlanFailure::kCancelled:
      return "cancelled";
    case PlanFailure::kInternal:
      return "internal";
  }
  return "internal";
}

const char* to_string(LinearSolver s) { return s == LinearSolver::kMumps ? "mumps" : "ldlt"; }

std::string half_step_progress(const Progress& p) {
  return "half-steps " + std::to_string(p.half_steps) + ", converged " +
         std::to_string(p.converged) + ", iterations " + std::to_string(p.iteration);
}

void PlanLimits::validate() const {
  if (!(max_planning_time_s > 0 && max_planning_time_s <= kMaxPlanningTime)) {
    throw std::invalid_argument("limits: max_planning_time_s must be in (0, " +
                                input::number(kMaxPlanningTime) + "] s, got " +
                                input::number(max_planning_time_s));
  }
  if (max_N < 2 || max_N > core::kMaxPoints) {
    throw std::invalid_argument("limits: max_N must be in [2, " + std::to_string(core::kMaxPoints) +
                                "], got " + std::to_string(max_N));
  }
  if (max_threads < 0 || max_threads > kMaxThreads) {
    throw std::invalid_argument("limits: max_threads must be in [0, " +
                                std::to_string(kMaxThreads) + "], got " +
                                std::to_string(max_threads));
  }
}

}  // namespace duo::planner
