#pragma once
// The terms of the paper's Eq. 10 for a finished plan, as plan.md's `cost` reports them:
// each summed over both robots and weighted by a1..a4. Exact formulas (no smoothing): Eq. 4
// with wrapped heading changes, Eq. 5 against the map inflated by the safety margin, Eq. 6,
// Eq. 8 (sign-fixed, K3 outside the band; evaluated once per robot, so counted twice, as
// each robot's objective holds it) and Eq. 9.

#include "duo/core/distance_field.hpp"
#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/costs/expansion.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner {

core::CostTerms evaluate_costs(const DuoPath& path, const core::Scenario& scenario,
                               const core::DistanceField& field,
                               const ExpansionCostFunction& expansion);

//! The same terms for the trajectories of any plan of `scenario` (the paths a mission drove,
//! sampled at the plan's points): on the scenario's map, at the plan's net length. Headings
//! are unwrapped along each path first. Throws std::invalid_argument when the two
//! trajectories differ in length or have fewer than two points.
core::CostTerms evaluate_plan_costs(const core::Plan& plan, const core::Scenario& scenario);

//! Separation |left_i - right_i| over the plan: minimum and maximum [m].
struct SeparationRange {
  double min{0.0};
  double max{0.0};
};
SeparationRange separation_range(const DuoPath& path);

}  // namespace duo::planner
