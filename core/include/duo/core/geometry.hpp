#pragma once
// Small planar value types shared by every component. Units: metres, radians.

#include <Eigen/Core>

namespace duo::core {

using Vec2 = Eigen::Vector2d;

//! A planar pose in the map frame: x right, y up, phi counter-clockwise from +x [rad].
struct Pose2 {
  double x{0.0};
  double y{0.0};
  double phi{0.0};

  Vec2 position() const { return {x, y}; }
  bool operator==(const Pose2&) const = default;
};

//! Wraps an angle into (-pi, pi].
double wrap_angle(double a);

//! The pose a fraction `u` of the way from `a` to `b`: position linear, heading along the
//! shorter way, wrapped. u outside [0, 1] extrapolates.
Pose2 interpolate(const Pose2& a, const Pose2& b, double u);

}  // namespace duo::core
