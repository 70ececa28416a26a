#pragma once
// ROS 2's own discovery data (docs/middleware.md, "Seen by ROS 2's tools"), DDS-free: every
// ROS 2 participant publishes on `ros_discovery_info` which nodes it holds and the gids of
// their readers and writers (rmw_dds_common's ParticipantEntitiesInfo, in ROS 2 Humble's
// layout), because DDS discovery alone knows participants and endpoints but not nodes. Here:
// a GUID as a Humble gid, our participant's message, and what we learn from other
// participants' messages. The DDS side is services/src/dds/ros_discovery_info.cpp.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "duo/services/identity.hpp"

namespace duo::services::ros_discovery {

//! The DDS topic (no rt/ prefix: rmw_fastrtps creates it with avoid_ros_namespace_conventions).
inline constexpr const char* kTopic = "ros_discovery_info";
inline constexpr const char* kType = "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_";

//! Humble's rmw_gid_t: RMW_GID_STORAGE_SIZE (24) bytes, of which Fast DDS and Cyclone fill the
//! first 16 with the entity's GUID and leave the rest zero.
using Gid = std::array<std::uint8_t, 24>;

Gid gid_of(const Guid& guid);
//! The GUID in a gid's first 16 bytes.
Guid guid_of(const Gid& gid);

struct NodeEntities {
  std::string ns;    // ROS's node namespace: "/duo/left", or "/" at the root
  std::string name;  // "bridge"
  std::vector<Gid> readers;
  std::vector<Gid> writers;
};

struct ParticipantEntities {
  Gid gid{};  // the participant's GUID (its prefix and entity id 0.0.1.c1) as a gid
  std::vector<NodeEntities> nodes;
};

//! "/duo/left" + "bridge" -> "/duo/left/bridge"; "/" + "talker" -> "/talker".
std::string fully_qualified(const std::string& ns, const std::string& name);

//! What one of our participants publishes: its one node and that node's endpoints.
ParticipantEntities participant_entities(const Guid& participant, const std::string& ns,
                                         const std::string& name, const std::vector<Guid>& readers,
                                         const std::vector<Guid>& writers);

//! The nodes other participants announced, as the last message of each says (a participant's
//! message replaces its previous one, as rmw_dds_common's GraphCache does).
class RosGraph {
 public:
  void update(const ParticipantEntities& info);
  //! Forgets the participant whose GUID prefix (first 12 bytes) `participant` has.
  void remove(const Guid& participant);
  //! Whether that participant announced its nodes (even none).
  bool knows(const Guid& participant) const;
  //! Its nodes' fully qualified names, in the order it announced them.
  std::vector<std::string> nodes_of(const Guid& participant) const;
  //! The node that announced `endpoint` among its readers or writers: fully qualified, or
  //! empty when no node of the endpoint's participant did.
  std::string node_of(const Guid& endpoint) const;

 private:
  using Prefix = std::array<std::uint8_t, 12>;
  static Prefix prefix_of(const Guid& guid);
  std::map<Prefix, ParticipantEntities> participants_;
};

}  // namespace duo::services::ros_discovery
