#include "duo/core/geometry.hpp"

#include <cmath>
#include <numbers>

namespace duo::core {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

Pose2 interpolate(const Pose2& a, const Pose2& b, double u) {
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y),
          wrap_angle(a.phi + u * wrap_angle(b.phi - a.phi))};
}

}  // namespace duo::core
