#pragma once
// A plan's trajectories as the optimiser's paths: the inverse of writing them out, with each
// robot's headings unwrapped along its path (plan.md wraps them into (-pi, pi]).

#include "duo/core/plan.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner {

//! The plan's left and right trajectories as a DuoPath, as many points as each has.
DuoPath path_of(const core::Plan& plan);

}  // namespace duo::planner
