#pragma once
// The ROS 2 message definitions (.msg text, MCAP schema encoding "ros2msg") of every type in
// our IDL, generated from idl/ at build time (mission/tools/idl_to_ros2msg.cpp). DDS-free: the
// recorder uses it for its MCAP schemas, and so can a tool that prints messages.

#include <string>
#include <string_view>
#include <vector>

namespace duo::mission {

struct MessageDefinition {
  std::string dds_name;  // "duo_msgs::msg::dds_::ControllerStatus_" (on the wire)
  std::string ros_name;  // "duo_msgs/msg/ControllerStatus"
  std::string fields;    // its own .msg lines: "builtin_interfaces/Time stamp\n..."
  //! rosbag2's full text: `fields`, then for each nested type (each once, depth first) a
  //! blank line, 80 '=', "MSG: pkg/Type" and its fields. What an MCAP "ros2msg" schema holds.
  std::string full_text;
};

//! Every type of idl/, in the order of its files.
const std::vector<MessageDefinition>& all_message_definitions();

//! The definition of a type named either way (DDS or ROS name); nullptr when not ours.
const MessageDefinition* find_message_definition(std::string_view name);

//! "duo_msgs::msg::dds_::ControllerStatus_" -> "duo_msgs/msg/ControllerStatus" (ROS 2's
//! mapping, for any type); the name itself when it is not of that form.
std::string ros_type_name(std::string_view dds_name);

}  // namespace duo::mission
