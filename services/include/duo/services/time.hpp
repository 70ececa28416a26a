#pragma once
// Conversions between clocks and builtin_interfaces/Time.

#include <chrono>

#include "builtin_interfaces/msg/Time.h"

namespace duo::services {

//! Wall-clock now as a ROS 2 time stamp (as rclcpp's system clock).
builtin_interfaces::msg::Time now_stamp();
builtin_interfaces::msg::Time to_stamp(std::chrono::system_clock::time_point t);
std::chrono::system_clock::time_point from_stamp(const builtin_interfaces::msg::Time& t);
double to_seconds(const builtin_interfaces::msg::Time& t);
builtin_interfaces::msg::Time stamp_from_seconds(double s);

}  // namespace duo::services
