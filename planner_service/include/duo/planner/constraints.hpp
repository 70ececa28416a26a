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

//! Coverage: `orientation` * cross(V_{k+1} - V_k, c - V_k) for edge k (0..3) of the
//! quadrilateral V = (L_i, L_{i+1}, R_{i+1}, R_i). A centre c is inside when all four are
//! >= 0 (orientation = sign of the quadrilateral's signed area). `path_is_left` says which
//! robot `path` is; `other` is the fixed one.
LocalTerm coverage_term(const RobotPath& path, const RobotPath& other, bool path_is_left, int i,
                        int edge, double orientation, const core::Vec2& center);
//! The same value with both paths fixed (for edges that do not involve the optimised robot).
double coverage_value(const RobotPath& left, const RobotPath& right, int i, int edge,
                      double orientation, const core::Vec2& center);

//! Non-enclosure: distance-field clearance of the point (1 - tau) p_i + tau q_i of chord i.
LocalTerm chord_clearance_term(const RobotPath& path, const RobotPath& other, int i, double tau,
                               const core::DistanceField& field);

//! Hessian of the distance field at p by central differences of its exact gradient.
Eigen::Matrix2d distance_hessian(const core::DistanceField& field, const core::Vec2& p);

}  // namespace duo::planner
