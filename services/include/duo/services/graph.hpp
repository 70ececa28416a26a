#pragma once
// What a node has discovered on its domain: participants (nodes) and endpoints (topics).

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "duo/services/identity.hpp"

namespace duo::services {

struct GraphParticipant {
  std::string name;  // the node's fully qualified name, e.g. "/duo/left/bridge"
  std::string guid;
};

struct GraphEndpoint {
  std::string topic;        // DDS topic name, e.g. "rt/duo/left/odom"
  std::string type;         // DDS type name, e.g. "nav_msgs::msg::dds_::Odometry_"
  std::string participant;  // node name of its owner
  Guid guid;                // the endpoint's own GUID (participant prefix + entity id)
  bool writer{false};
  bool reliable{false};
  bool transient_local{false};
  // The QoS discovery carries (DDS's SEDP). History kind and depth are not among them: they are
  // local to the endpoint, which is why `ros2 topic info -v` prints them as UNKNOWN too.
  enum class Liveliness { kAutomatic, kManualByParticipant, kManualByTopic };
  Liveliness liveliness{Liveliness::kAutomatic};
  // nullopt: infinite, DDS's default for each.
  std::optional<std::chrono::nanoseconds> deadline;
  std::optional<std::chrono::nanoseconds> lifespan;
  std::optional<std::chrono::nanoseconds> liveliness_lease;
};

struct GraphSnapshot {
  std::vector<GraphParticipant> participants;
  std::vector<GraphEndpoint> endpoints;
};

//! ROS 2 name mapping: "/duo/left/odom" -> "rt/duo/left/odom".
std::string topic_to_dds(const std::string& ros_topic);
//! "rt/duo/left/odom" -> "/duo/left/odom"; empty for DDS topics that are not ROS topics.
std::string dds_to_topic(const std::string& dds_topic);
//! ROS 2 service mapping: "/duo/plan" -> {"rq/duo/planRequest", "rr/duo/planReply"}.
std::string service_request_topic(const std::string& ros_service);
std::string service_reply_topic(const std::string& ros_service);

}  // namespace duo::services
