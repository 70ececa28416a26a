#pragma once
// A simulated robot: the full dynamics of Eq. 12 integrated with RK4. The closed-loop tests and
// the benchmark drive it; the controller never sees it.

#include "duo/controller/dynamics.hpp"

namespace duo::controller {

//! A force acting on the robot, fixed in its own frame (the net pulling backwards and sideways).
struct BodyForce {
  Vec2 force_body{Vec2::Zero()};  // [N], robot frame: x ahead, y left
  Vec2 point_body{Vec2::Zero()};  // where it acts [m], robot frame relative to P0
};

class Plant {
 public:
  Plant(const RobotParams& params, const Vec3& q0);

  //! Advances by `dt` with the wheel torques held (tau_right, tau_left).
  void step(const Vec2& tau, double dt);

  //! The true parameters may change between steps (a payload being gathered).
  void set_params(const RobotParams& params) { params_ = params; }
  void set_body_force(const BodyForce& f) { force_ = f; }

  const Vec3& q() const { return q_; }
  const Vec3& q_dot() const { return q_dot_; }
  //! (nu, omega) from q' (the least-squares inverse of S, exact when q' = S v).
  Vec2 v() const;
  const RobotParams& params() const { return params_; }

 private:
  Vec3 external(const Vec3& q) const;

  RobotParams params_;
  BodyForce force_;
  Vec3 q_;
  Vec3 q_dot_{Vec3::Zero()};
};

}  // namespace duo::controller
