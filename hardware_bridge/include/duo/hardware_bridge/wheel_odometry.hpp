#pragma once
// Differential-drive odometry from the two wheel angles. The wheel radius and separation are
// the robot description's (odometry_config() in bridge_config.hpp).

#include "duo/common/config/fields.hpp"

namespace duo::hardware_bridge {

//! Built from the robot description: it holds no robot numbers of its own.
struct OdometryConfig {
  double wheel_radius{0};      // [m]
  double wheel_separation{0};  // [m], between the wheels' contact points

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("wheel_radius", wheel_radius, "m", Rule::positive(), "r");
    a.field("wheel_separation", wheel_separation, "m", Rule::positive(),
            "2R, between the wheels' contact points");
  }
};

struct OdometryState {
  double x{0}, y{0}, theta{0};  // [m], [m], [rad] in the odometry frame, theta wrapped
  double linear{0};             // [m/s] forward
  double angular{0};            // [rad/s] counter-clockwise
};

class WheelOdometry {
 public:
  //! Throws duo::config::ConfigError when the config breaks its rules.
  explicit WheelOdometry(OdometryConfig config);

  //! Integrates the motion since the previous call: each step is an exact circular arc.
  //! Velocities come from the wheel velocities (not from differencing angles).
  void update(double left_angle, double right_angle, double left_velocity, double right_velocity);
  //! The next update only sets the baseline (after a reconnect, when angles restart).
  void rebaseline() { have_baseline_ = false; }
  const OdometryState& state() const { return state_; }

 private:
  OdometryConfig config_;
  OdometryState state_;
  bool have_baseline_{false};
  double last_left_{0}, last_right_{0};
};

}  // namespace duo::hardware_bridge
