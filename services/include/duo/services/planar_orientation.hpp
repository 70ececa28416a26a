#pragma once
// A planar heading in a geometry_msgs/Quaternion, one way each: every publisher of a pose or
// odometry (bridge, simulator, localiser) writes it, and every reader (controller, localiser,
// mission client) reads it, through here.

#include "duo/msgs/all.hpp"

namespace duo::services {

//! The rotation about +z by `yaw` [rad].
geometry_msgs::msg::Quaternion orientation_of_yaw(double yaw);
//! The heading of `q` about +z [rad, in (-pi, pi]]; any roll or pitch is ignored.
double yaw_of(const geometry_msgs::msg::Quaternion& q);

}  // namespace duo::services
