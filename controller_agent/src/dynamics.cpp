#include "duo/controller/dynamics.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace duo::controller {

// Notation: e = com_offset (CoM ahead of P0), a = point_offset (P0 ahead of the axle).
// With e = -d and a = d these are the paper's Eqs. 13-14 term for term, except C(1,2): the
// paper prints -m d phi' sin(phi); the Lagrangian of M gives +m d phi' sin(phi) (a
// test checks that M' - 2C is skew-symmetric, which only the corrected sign satisfies).

Mat3 inertia_matrix(const RobotParams& p, const Vec3& q) {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  const double me = p.mass * p.com_offset;
  Mat3 m;
  m << p.mass, 0.0, -me * s,  //
      0.0, p.mass, me * c,    //
      -me * s, me * c, p.inertia;
  return m;
}

Mat3 coriolis_matrix(const RobotParams& p, const Vec3& q, const Vec3& q_dot) {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  const double me_w = p.mass * p.com_offset * q_dot.z();
  Mat3 m = Mat3::Zero();
  m(0, 2) = -me_w * c;
  m(1, 2) = -me_w * s;
  return m;
}

Mat32 input_matrix(const RobotParams& p, const Vec3& q) {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  Mat32 b;
  b << c, c,  //
      s, s,   //
      p.half_track, -p.half_track;
  return b / p.wheel_radius;
}

RowVec3 constraint_matrix(const RobotParams& p, const Vec3& q) {
  return {-std::sin(q.z()), std::cos(q.z()), -p.point_offset};
}

Mat32 velocity_basis(const RobotParams& p, const Vec3& q) {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  const double a = p.point_offset;
  Mat32 m;
  m << c, -a * s,  //
      s, a * c,    //
      0.0, 1.0;
  return m;
}

Mat32 velocity_basis_rate(const RobotParams& p, const Vec3& q, double omega) {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  const double a = p.point_offset;
  Mat32 m;
  m << -s, -a * c,  //
      c, -a * s,    //
      0.0, 0.0;
  return m * omega;
}

double paper_constraint_force(const RobotParams& p, const Vec3& q, const Vec3& q_dot) {
  return -p.mass * (q_dot.x() * std::cos(q.z()) + q_dot.y() * std::sin(q.z())) * q_dot.z();
}

ReducedModel reduced_model(const RobotParams& p, const Vec3& q, const Vec2& v) {
  const Mat32 s = velocity_basis(p, q);
  const Mat3 m = inertia_matrix(p, q);
  const Vec3 q_dot = s * v;
  ReducedModel r;
  r.M_bar = s.transpose() * m * s;
  r.C_bar = s.transpose() * m * velocity_basis_rate(p, q, v.y()) +
            s.transpose() * coriolis_matrix(p, q, q_dot) * s;
  r.B_bar = s.transpose() * input_matrix(p, q);
  return r;
}

Vec3 pose_rate(const RobotParams& p, const Vec3& q, const Vec2& v) {
  return velocity_basis(p, q) * v;
}

FullAcceleration full_acceleration(const RobotParams& p, const Vec3& q, const Vec3& q_dot,
                                   const Vec2& tau, const Vec3& external) {
  // [M A^T; A 0] [q''; lambda] = [B tau + f - C q'; -A' q'], A' = phi' (-cos, -sin, 0).
  const RowVec3 a = constraint_matrix(p, q);
  const RowVec3 a_dot{-std::cos(q.z()) * q_dot.z(), -std::sin(q.z()) * q_dot.z(), 0.0};
  Eigen::Matrix4d kkt = Eigen::Matrix4d::Zero();
  kkt.topLeftCorner<3, 3>() = inertia_matrix(p, q);
  kkt.topRightCorner<3, 1>() = a.transpose();
  kkt.bottomLeftCorner<1, 3>() = a;
  Eigen::Vector4d rhs;
  rhs.head<3>() = input_matrix(p, q) * tau + external - coriolis_matrix(p, q, q_dot) * q_dot;
  rhs(3) = -a_dot.dot(q_dot);
  const Eigen::Vector4d x = kkt.partialPivLu().solve(rhs);
  return {x.head<3>(), x(3)};
}

Vec2 reduced_acceleration(const RobotParams& p, const Vec3& q, const Vec2& v, const Vec2& tau,
                          const Vec3& external) {
  const ReducedModel r = reduced_model(p, q, v);
  const Vec2 rhs = r.B_bar * tau + velocity_basis(p, q).transpose() * external - r.C_bar * v;
  return r.M_bar.partialPivLu().solve(rhs);
}

Vec3 generalised_force(const Vec3& q, const Vec2& force_world, const Vec2& point_body) {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  const Vec2 arm{c * point_body.x() - s * point_body.y(), s * point_body.x() + c * point_body.y()};
  return {force_world.x(), force_world.y(), arm.x() * force_world.y() - arm.y() * force_world.x()};
}

}  // namespace duo::controller
