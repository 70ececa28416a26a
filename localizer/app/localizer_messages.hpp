#pragma once
// Conversions between the DDS messages and the localiser library's types: the only place
// duo-localizer touches both.

#include <string>

#include "duo/localizer/localization.hpp"
#include "duo/localizer/revolution.hpp"
#include "duo/msgs/all.hpp"

namespace duo::localizer::app {

//! The map pose of a PoseStamped (yaw from the quaternion) at its stamp.
TimedPose to_timed_pose(const geometry_msgs::msg::PoseStamped& m);
//! The odometry-frame pose of the bridge's Odometry at its stamp.
TimedPose to_timed_pose(const nav_msgs::msg::Odometry& m);

//! A revolution as sensor_msgs/LaserScan in the scanner's frame `frame_id`, in the order the
//! readings were taken (docs/localization.md, "The angle convention"): angle_min 0,
//! angle_increment -1 degree (the LDS-01 turns clockwise), time_increment period/360, the
//! stamp reading 0's instant; a reading with no return is 0, below range_min.
sensor_msgs::msg::LaserScan to_scan_message(const Revolution& rev, const std::string& frame_id);

geometry_msgs::msg::PoseStamped to_pose_message(const PoseEstimate& e, double stamp);
//! The covariance in ROS's 6x6 row-major (x, y, z, roll, pitch, yaw); z, roll and pitch are
//! not estimated and get a large variance, as a planar localiser's do.
geometry_msgs::msg::PoseWithCovarianceStamped to_pose_with_covariance_message(const PoseEstimate& e,
                                                                              double stamp);

struct StatusExtras {
  std::string robot;
  std::string port;
  std::uint64_t decode_errors{0};
  std::uint64_t reconnects{0};
  double scan_rate_hz{0};
  double latency_ms{0};
};
duo_msgs::msg::LocalizerStatus to_status_message(const LocalizationStatus& s,
                                                 const StatusExtras& extras);

}  // namespace duo::localizer::app
