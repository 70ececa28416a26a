#pragma once
// The dynamics of a wheeled mobile robot, paper Eqs. 12-17:
//   M(q) q'' + C(q, q') q' = B(q) tau - A(q)^T lambda,   A(q) q' = 0,
//   q' = S(q) v,  v = (nu, omega),
//   Mbar v' + Cbar v = Bbar tau  with  Mbar = S^T M S,  Bbar = S^T B,
//   Cbar = S^T M S' + S^T C S   (the paper prints "S M S'", which has no meaning for a 3x2 S).
// Wheel torques are ordered tau = (tau_right, tau_left): the third row of B is (R, -R)/r, so a
// larger right-wheel torque turns the robot counter-clockwise (phi grows).

#include <Eigen/Core>

#include "duo/controller/robot_params.hpp"

namespace duo::controller {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Mat23 = Eigen::Matrix<double, 2, 3>;
using RowVec3 = Eigen::RowVector3d;

Mat3 inertia_matrix(const RobotParams& p, const Vec3& q);                      // M(q), Eq. 13
Mat3 coriolis_matrix(const RobotParams& p, const Vec3& q, const Vec3& q_dot);  // C(q, q')
Mat32 input_matrix(const RobotParams& p, const Vec3& q);                       // B(q)
RowVec3 constraint_matrix(const RobotParams& p, const Vec3& q);                // A(q)
Mat32 velocity_basis(const RobotParams& p, const Vec3& q);                     // S(q), Eq. 14
Mat32 velocity_basis_rate(const RobotParams& p, const Vec3& q, double omega);  // S'(q)

//! The paper's closed form lambda = -m (x' cos phi + y' sin phi) phi'; exact in the paper's
//! geometry (RobotParams::paper_geometry), where the CoM sits on the wheel axle.
double paper_constraint_force(const RobotParams& p, const Vec3& q, const Vec3& q_dot);

//! The reduced model of Eq. 17.
struct ReducedModel {
  Mat2 M_bar;  // S^T M S
  Mat2 C_bar;  // S^T M S' + S^T C S
  Mat2 B_bar;  // S^T B
};
//! Eq. 17 at the state (q, v); q' = S(q) v.
ReducedModel reduced_model(const RobotParams& p, const Vec3& q, const Vec2& v);

//! Eq. 15: q' = S(q) v.
Vec3 pose_rate(const RobotParams& p, const Vec3& q, const Vec2& v);

//! The full model's answer: accelerations and the constraint force that keeps A q' = 0.
struct FullAcceleration {
  Vec3 q_ddot;
  double lambda{0};
};
//! Solves Eq. 12 together with the differentiated constraint A q'' + A' q' = 0.
//! `external` is a generalised force (x, y, phi) added to B tau (payload drag, the net).
FullAcceleration full_acceleration(const RobotParams& p, const Vec3& q, const Vec3& q_dot,
                                   const Vec2& tau, const Vec3& external = Vec3::Zero());

//! v' of Eq. 17: Mbar^-1 (Bbar tau + S^T external - Cbar v).
Vec2 reduced_acceleration(const RobotParams& p, const Vec3& q, const Vec2& v, const Vec2& tau,
                          const Vec3& external = Vec3::Zero());

//! The generalised force of a force `force_world` [N] (map frame) applied at the body point
//! `point_body` [m] (robot frame: x ahead, y left, relative to P0).
Vec3 generalised_force(const Vec3& q, const Vec2& force_world, const Vec2& point_body);

}  // namespace duo::controller
