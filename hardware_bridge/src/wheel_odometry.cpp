#include "duo/hardware_bridge/wheel_odometry.hpp"

#include <cmath>
#include <numbers>

namespace duo::hardware_bridge {

WheelOdometry::WheelOdometry(OdometryConfig config) : config_(config) {
  duo::config::validate(config_, "odometry");
}

void WheelOdometry::update(double left_angle, double right_angle, double left_velocity,
                           double right_velocity) {
  const double r = config_.wheel_radius;
  const double b = config_.wheel_separation;
  state_.linear = r * (left_velocity + right_velocity) / 2;
  state_.angular = r * (right_velocity - left_velocity) / b;
  if (!have_baseline_) {
    last_left_ = left_angle;
    last_right_ = right_angle;
    have_baseline_ = true;
    return;
  }
  const double dl = r * (left_angle - last_left_);
  const double dr = r * (right_angle - last_right_);
  last_left_ = left_angle;
  last_right_ = right_angle;
  const double ds = (dl + dr) / 2;
  const double dtheta = (dr - dl) / b;
  const double theta0 = state_.theta;
  if (std::abs(dtheta) < 1e-9) {
    state_.x += ds * std::cos(theta0 + dtheta / 2);
    state_.y += ds * std::sin(theta0 + dtheta / 2);
  } else {
    const double radius = ds / dtheta;
    state_.x += radius * (std::sin(theta0 + dtheta) - std::sin(theta0));
    state_.y -= radius * (std::cos(theta0 + dtheta) - std::cos(theta0));
  }
  state_.theta = std::remainder(theta0 + dtheta, 2 * std::numbers::pi);
}

}  // namespace duo::hardware_bridge
