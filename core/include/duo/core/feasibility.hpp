#pragma once
// The eight feasibility checks of ../shared/spec/plan.md, exactly as written.

#include <array>
#include <string>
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

//! Whether p lies in the convex hull of four points (boundary included): the region the net's
//! chord sweeps over in one step, {left_i, left_i+1, right_i+1, right_i} (checks 6 and 7).
bool in_convex_hull(const Vec2& p, const std::array<Vec2, 4>& quad);

//! Runs all eight checks on the plan's points as written, against the scenario's map before
//! inflation, with the plan's own net_length. Violations come in check order, then robot, then
//! index. Throws std::invalid_argument unless the trajectories are equal and non-empty.
FeasibilityReport check_plan(const Scenario& scenario, const Plan& plan);

//! One line for a violation: "check 3 (separation) left [12]: <detail>".
std::string describe(const Violation& v);

}  // namespace duo::core
