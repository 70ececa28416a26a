#pragma once
// The eight feasibility checks of ../shared/spec/plan.md, exactly as written.

#include <vector>

#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"

namespace duo::core {

struct FeasibilityReport {
  bool feasible{true};
  std::vector<Violation> violations;
};

//! d_min of plan.md check 3: max(0.1 * net_length, 2 * robot_radius).
double separation_min(double net_length, double robot_radius);

//! Runs all eight checks on the plan's points as written, against the scenario's map before
//! inflation. Never throws on a well-formed plan (equal, non-empty trajectories).
FeasibilityReport check_plan(const Scenario& scenario, const Plan& plan);

}  // namespace duo::core
