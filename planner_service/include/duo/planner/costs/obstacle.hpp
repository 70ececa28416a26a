#pragma once
// Obstacle costs, the paper's Eqs. 5-7.
//
// Eq. 6 (objects as obstacles) is used as printed: (K2/2)(1/D - 1/r)^2 inside the circle,
// 0 outside. It is C1 at D = r (value and slope vanish there), which Ipopt tolerates.
// Eq. 5 (physical obstacles) is a step: zero gradient almost everywhere, so it cannot steer
// a gradient solver. The optimiser replaces it with a hard clearance constraint on the
// smooth distance field (see constraints.hpp), and J_obs,1 is still reported on the result.

#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/local_term.hpp"
#include "duo/planner/radial.hpp"

namespace duo::planner {

//! Eq. 6 as a function of the distance D to the circle centre.
Scalar1 object_potential(double distance, double radius, double K2);

//! Eq. 6 for point i of the path and one circle (a one-point term).
LocalTerm object_term(const RobotPath& path, int i, const core::Circle& circle, double K2);

//! Sum over points and circles of Eq. 6.
double object_cost(const RobotPath& path, const std::vector<core::Circle>& circles, double K2);

//! Eq. 5 as reported: K1 for every point inside the map inflated by the safety margin
//! (distance to the nearest obstacle below `margin`), 0 elsewhere.
double obstacle_step_cost(const RobotPath& path, const core::DistanceField& field, double margin,
                          double K1);

}  // namespace duo::planner
