#include "duo/controller/plant.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace duo::controller {

Plant::Plant(const RobotParams& params, const Vec3& q0) : params_(params), q_(q0) {
  params_.validate();
}

Vec3 Plant::external(const Vec3& q) const {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  const Vec2 f_world{c * force_.force_body.x() - s * force_.force_body.y(),
                     s * force_.force_body.x() + c * force_.force_body.y()};
  return generalised_force(q, f_world, force_.point_body);
}

Vec2 Plant::v() const {
  const Mat32 s = velocity_basis(params_, q_);
  return (s.transpose() * s).ldlt().solve(s.transpose() * q_dot_);
}

void Plant::step(const Vec2& tau, double dt) {
  // RK4 on the state (q, q'); the force is re-evaluated at each stage so it turns with the robot.
  const auto deriv = [&](const Vec3& q, const Vec3& qd) {
    return full_acceleration(params_, q, qd, tau, external(q)).q_ddot;
  };
  const Vec3 k1q = q_dot_, k1v = deriv(q_, q_dot_);
  const Vec3 k2q = q_dot_ + 0.5 * dt * k1v, k2v = deriv(q_ + 0.5 * dt * k1q, k2q);
  const Vec3 k3q = q_dot_ + 0.5 * dt * k2v, k3v = deriv(q_ + 0.5 * dt * k2q, k3q);
  const Vec3 k4q = q_dot_ + dt * k3v, k4v = deriv(q_ + dt * k3q, k4q);
  q_ += dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  q_dot_ += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  // Integration drifts q' off the constraint surface A q' = 0; project it back onto S's range.
  const Mat32 s = velocity_basis(params_, q_);
  q_dot_ = s * (s.transpose() * s).ldlt().solve(s.transpose() * q_dot_);
}

}  // namespace duo::controller
