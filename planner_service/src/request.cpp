#include "duo/planner/request.hpp"

#include <cmath>
#include <stdexcept>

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

void PlanLimits::validate() const {
  if (!(max_planning_time_s > 0) || std::isnan(max_planning_time_s)) {
    throw std::invalid_argument("limits: max_planning_time_s must be positive, got " +
                                std::to_string(max_planning_time_s));
  }
  if (max_N < 2)
    throw std::invalid_argument("limits: max_N must be >= 2, got " + std::to_string(max_N));
  if (max_threads < 0) throw std::invalid_argument("limits: max_threads must be >= 0");
}

}  // namespace duo::planner
