#include "duo/controller/robot_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace duo::controller {

namespace {
void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("robot.") + name + " must be a positive number, got " +
                                std::to_string(value));
  }
}
void require_finite(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("robot.") + name + " must be finite");
  }
}
}  // namespace

void RobotParams::validate() const {
  require_positive(mass, "mass");
  require_positive(inertia, "inertia");
  require_positive(half_track, "half_track");
  require_positive(wheel_radius, "wheel_radius");
  require_finite(com_offset, "com_offset");
  require_finite(point_offset, "point_offset");
  // Mbar(1,1) = J + m a^2 + 2 m e a is the rotational inertia about the axle; it must be > 0
  // or the reduced model is not invertible.
  const double axle_inertia =
      inertia + mass * point_offset * point_offset + 2.0 * mass * com_offset * point_offset;
  if (axle_inertia <= 0.0) {
    throw std::invalid_argument(
        "robot.inertia is too small for the given offsets: the inertia about the wheel axle "
        "(J + m a^2 + 2 m e a) must be positive");
  }
}

}  // namespace duo::controller
