#pragma once
// Everything the stages need to know about one net length, computed once per length before
// any stage runs (internal): the net's band, and the options of the centerline, of the
// offsets and of the optimiser, each derived from the scenario and the length in one place.

#include "duo/core/scenario.hpp"
#include "duo/planner/baseline.hpp"
#include "duo/planner/centerline.hpp"
#include "duo/planner/offset_profile.hpp"
#include "duo/planner/trajectory_optimizer.hpp"

namespace duo::planner::internal {

struct LengthContext {
  double net_length{0};  // d_max [m]
  double d_min{0};       // plan.md check 3
  double d_rest{0};      // 2 d_max / pi, the paper's half circle
  CenterlineOptions centerline;
  OffsetProfileOptions offsets;  // stage 2's search for the robots' offsets
  BaselineOptions baseline;      // Eqs. 1-3 point by point, where no offset profile exists
  OptimizerSettings optimizer;
};

//! The context of `net_length` for `scenario` (validated by core).
LengthContext make_length_context(const core::Scenario& scenario, double net_length,
                                  LinearSolver linear_solver = LinearSolver::kLdlt);

}  // namespace duo::planner::internal
