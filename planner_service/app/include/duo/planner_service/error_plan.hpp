#pragma once
// The plan a refused or failed request answers with: status error, no trajectories.

#include <string>

#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"

namespace duo::planner_service {

inline core::Plan error_plan(const core::Scenario& s, const std::string& message) {
  core::Plan p;
  p.scenario = s.name;
  p.status = core::PlanStatus::kError;
  p.message = message;
  p.step_time = s.planner.step_time;
  return p;
}

}  // namespace duo::planner_service
