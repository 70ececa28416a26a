#include "duo/services/planar_orientation.hpp"

#include <cmath>

namespace duo::services {

geometry_msgs::msg::Quaternion orientation_of_yaw(double yaw) {
  geometry_msgs::msg::Quaternion q;
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(yaw / 2));
  q.w(std::cos(yaw / 2));
  return q;
}

double yaw_of(const geometry_msgs::msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace duo::services
