#pragma once
// The constraint families of one half-step of Algorithm 1 (the paper's Eq. 11, object
// coverage and non-enclosure, plus what plan.md's checks need), each as a LocalTerm on the
// optimised robot's path. Bounds are applied by the caller (trajectory optimiser).

#include "duo/core/distance_field.hpp"
#include "duo/core/geometry.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner {

//! Eq. 11, length part, squared to be smooth at zero: |p_{i+1} - p_i|^2 <= DeltaL_max^2.
LocalTerm step_length_sq_term(const RobotPath& path, int i);

//! Eq. 11, turn part (linear): phi_{i+1} - phi_i in [-DeltaPhi_max, DeltaPhi_max].
LocalTerm turn_term(const RobotPath& path, int i);

//! plan.md check 8 made smooth: with w the sideways and u the forward component of the step
//! p_{i+1} - p_i in the frame of phi_i, w^2 - sin^2(theta) (u^2 + w^2) <= 0 says that the
//! step is within theta of the heading or of its reverse (backing up is allowed).
LocalTerm heading_term(const RobotPath& path, int i, double sin_theta);

//! Distance-field clearance of point i (>= safety margin). The field is C1 (bicubic); its
//! Hessian is the central difference of its exact gradient (see docs/planner.md).
LocalTerm clearance_term(const RobotPath& path, int i, const core::DistanceField& field);

//! Separation |p_i - q_i| against the other, fixed robot.
LocalTerm separation_term(const RobotPath& path, const RobotPath& other, int i);

//! Squared distance from point i to an object centre (plan.md check 5, hard).
LocalTerm object_clearance_sq_term(const RobotPath& path, int i, const core::Vec2& center);

//! Coverage, on chord i = L_i R_i: `part` 0 is cross(R_i - L_i, c - L_i), kept near zero
//! (c on the chord's line); parts 1 and 2 are (c - L_i).(R_i - L_i) and (c - R_i).(L_i - R_i),
//! kept positive (c between the two robots). A centre on chord i lies in the hull of the
//! quadrilaterals i-1 and i on either side of it, whatever their shape (a turning duo's
//! quadrilaterals can be non-convex or crossed, which defeats an edge-by-edge test).
//! `path` is the optimised robot (left when `path_is_left`), `other` the fixed one.
LocalTerm coverage_term(const RobotPath& path, const RobotPath& other, bool path_is_left, int i,
                        int part, const core::Vec2& center);
//! The same value with both paths given.
double coverage_value(const RobotPath& left, const RobotPath& right, int i, int part,
                      const core::Vec2& center);

//! Non-enclosure: distance-field clearance of the point (1 - tau) p_i + tau q_i of chord i.
LocalTerm chord_clearance_term(const RobotPath& path, const RobotPath& other, int i, double tau,
                               const core::DistanceField& field);

//! Hessian of the distance field at p by central differences of its exact gradient.
Eigen::Matrix2d distance_hessian(const core::DistanceField& field, const core::Vec2& p);

}  // namespace duo::planner
