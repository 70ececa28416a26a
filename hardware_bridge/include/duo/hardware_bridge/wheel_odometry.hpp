#pragma once
// Differential-drive odometry from the two wheel angles (TurtleBot3 Waffle Pi: radius
// 0.033 m, separation 0.287 m, from the config).

namespace duo::hardware_bridge {

struct OdometryConfig {
  double wheel_radius{0.033};      // [m]
  double wheel_separation{0.287};  // [m], between the wheels' contact points
  //! Throws std::invalid_argument naming the field.
  void validate() const;
};

struct OdometryState {
  double x{0}, y{0}, theta{0};  // [m], [m], [rad] in the odometry frame, theta wrapped
  double linear{0};             // [m/s] forward
  double angular{0};            // [rad/s] counter-clockwise
};

class WheelOdometry {
 public:
  explicit WheelOdometry(OdometryConfig config = {});

  //! Integrates the motion since the previous call: each step is an exact circular arc.
  //! Velocities come from the wheel velocities (not from differencing angles).
  void update(double left_angle, double right_angle, double left_velocity,
              double right_velocity);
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
