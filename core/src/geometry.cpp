#include "duo/core/geometry.hpp"

#include <cmath>
#include <numbers>

namespace duo::core {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace duo::core
