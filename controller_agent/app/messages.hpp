#pragma once
// Conversions between the DDS messages and the controller library's types: the only place
// duo-controller touches both.

#include <cstddef>
#include <optional>
#include <string>

#include "duo/common/rate_loop.hpp"
#include "duo/controller/agent.hpp"
#include "duo/msgs/all.hpp"

namespace duo::controller::app {

AgentPlan to_agent_plan(const duo_msgs::msg::DuoPlan& m);
//! (x, y, yaw) of a PoseStamped: yaw from the quaternion, any roll/pitch ignored.
Vec3 to_pose(const geometry_msgs::msg::PoseStamped& m);
//! (nu, omega) of an Odometry's twist (base frame).
Vec2 to_velocity(const nav_msgs::msg::Odometry& m);
//! (nu, omega) from the two wheels' speeds [rad/s] under the description's joint names;
//! nullopt when a joint is missing.
std::optional<Vec2> to_velocity(const sensor_msgs::msg::JointState& m,
                                const duo::RobotDescription& robot);

//! The partner's controller_status as the agent takes it. A state string this build does not
//! know (a newer or broken partner) is taken as `stopped` with a reason naming it: the net
//! joins the robots, so a partner we cannot read is not one we keep tracking beside.
struct PartnerStatus {
  PartnerReport report;
  bool known{true};  // false: the state string was not one of ours (the program logs it)
};
PartnerStatus to_partner_status(const duo_msgs::msg::ControllerStatus& m);

//! The longest reason a controller_status carries; a longer one is cut, with "...".
constexpr std::size_t kMaxReasonChars = 1000;
duo_msgs::msg::ControllerStatus to_message(const AgentStatus& s, const std::string& robot,
                                           const duo::common::LoopStats& loop);

}  // namespace duo::controller::app
