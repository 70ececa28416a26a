#pragma once
// The bridge's samples and status as the messages of topics.md.

#include "duo/common/rate_loop.hpp"
#include "duo/common/stop_latch.hpp"
#include "duo/hardware_bridge/bridge.hpp"
#include "duo/msgs/all.hpp"

namespace duo::hardware_bridge::app {

//! sensor_msgs/JointState: position [rad], velocity [rad/s], effort [N·m], + forward; the
//! joint names are the robot description's.
sensor_msgs::msg::JointState to_joint_state(const BridgeSample& sample,
                                            const WheelDriverConfig& driver);

//! nav_msgs/Odometry in frame "<robot>/odom", child "<robot>/base_footprint".
nav_msgs::msg::Odometry to_odometry(const BridgeSample& sample, const BridgeConfig& config);

duo_msgs::msg::BridgeStatus to_bridge_status(const BridgeStatusSnapshot& status,
                                             const duo::common::LoopStats& loop,
                                             const Bridge& bridge);

//! duo_msgs/Stop <-> the latch's command (the stamp as nanoseconds since the epoch).

}  // namespace duo::hardware_bridge::app
