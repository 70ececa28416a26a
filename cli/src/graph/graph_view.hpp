#pragma once
// The graph commands' DDS-free half (`duo topic list|info`, `duo node list|info`): what they
// print, computed from a GraphSnapshot, in ros2cli's layout. The DDS half (a Node listening
// for the discovery window) is in cmd_topic.cpp and cmd_node.cpp.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "duo/services/graph.hpp"

namespace duo::cli::graph {

//! "nav_msgs::msg::dds_::Odometry_" -> "nav_msgs/msg/Odometry", as ROS 2 names types. A name
//! that is not in ROS 2's DDS form (another DDS application's type) comes back as it is.
std::string ros_type(const std::string& dds_type);
//! A service's request type "duo_msgs::srv::dds_::PlanTask_Request_" -> "duo_msgs/srv/PlanTask".
std::string ros_service_type(const std::string& dds_request_type);

//! A node's name and namespace from its participant's name: "/duo/left/bridge" ->
//! {"bridge", "/duo/left"}; "/talker" -> {"talker", "/"}.
struct NodeName {
  std::string name;
  std::string ns;
};
NodeName split_node_name(const std::string& fully_qualified);

//! The node each endpoint belongs to, by its participant's name: a node's raw-subscription
//! participant "<name>_raw" (Node::create_raw_subscription) folds into "<name>" when that one
//! is on the domain too. Empty for a participant without a name (another DDS application).
std::string node_of(const std::string& participant, const services::GraphSnapshot& graph);

//! Every node on the domain, sorted and once each: the named participants, the raw ones folded,
//! hidden ones (whose own name starts with '_', as ros2 hides them: `duo`'s own) left out.
std::vector<std::string> node_list(const services::GraphSnapshot& graph);

//! ROS topics (rt/...) and their ROS types, by name; services' rq/rr and non-ROS topics left out.
std::map<std::string, std::set<std::string>> topics(const services::GraphSnapshot& graph);

//! Why `reader` cannot match `writer` (DDS's requested-vs-offered rules for reliability,
//! durability, deadline and liveliness), one phrase per policy; empty when they are compatible.
std::vector<std::string> incompatibilities(const services::GraphEndpoint& writer,
                                           const services::GraphEndpoint& reader);

//! "01.0f.ba.ec...", the 16 bytes of a GUID in hex, dot-separated, as ros2 prints a GID.
std::string gid_string(const services::Guid& guid);

//! `duo topic list [-t]`: one line per topic, "/duo/left/odom [nav_msgs/msg/Odometry]" with -t.
std::string format_topic_list(const services::GraphSnapshot& graph, bool with_types);
//! `duo topic info TOPIC [-v]` as `ros2 topic info` prints it, then one warning line per
//! incompatible reader/writer pair. nullopt: nobody on the domain has the topic.
std::optional<std::string> format_topic_info(const services::GraphSnapshot& graph,
                                             const std::string& topic, bool verbose);
//! `duo node info NODE` as `ros2 node info` prints it; nullopt when the node is not seen.
std::optional<std::string> format_node_info(const services::GraphSnapshot& graph,
                                            const std::string& node);

}  // namespace duo::cli::graph
