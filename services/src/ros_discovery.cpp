#include "duo/services/ros_discovery.hpp"

#include <algorithm>

namespace duo::services::ros_discovery {

Gid gid_of(const Guid& guid) {
  // As rmw_fastrtps_shared_cpp's create_rmw_gid: a zeroed rmw_gid_t, then the GUID's prefix
  // and entity id copied into its first 16 bytes.
  Gid gid{};
  std::copy(guid.bytes.begin(), guid.bytes.end(), gid.begin());
  return gid;
}

Guid guid_of(const Gid& gid) {
  Guid guid;
  std::copy(gid.begin(), gid.begin() + guid.bytes.size(), guid.bytes.begin());
  return guid;
}

std::string fully_qualified(const std::string& ns, const std::string& name) {
  if (ns.empty() || ns == "/") return "/" + name;
  return ns + "/" + name;
}

ParticipantEntities participant_entities(const Guid& participant, const std::string& ns,
                                         const std::string& name, const std::vector<Guid>& readers,
                                         const std::vector<Guid>& writers) {
  NodeEntities node;
  node.ns = ns.empty() ? "/" : ns;
  node.name = name;
  for (const auto& r : readers) node.readers.push_back(gid_of(r));
  for (const auto& w : writers) node.writers.push_back(gid_of(w));
  return {gid_of(participant), {std::move(node)}};
}

RosGraph::Prefix RosGraph::prefix_of(const Guid& guid) {
  Prefix p{};
  std::copy(guid.bytes.begin(), guid.bytes.begin() + p.size(), p.begin());
  return p;
}

void RosGraph::update(const ParticipantEntities& info) {
  participants_[prefix_of(guid_of(info.gid))] = info;
}

void RosGraph::remove(const Guid& participant) { participants_.erase(prefix_of(participant)); }

bool RosGraph::knows(const Guid& participant) const {
  return participants_.count(prefix_of(participant)) != 0;
}

std::vector<std::string> RosGraph::nodes_of(const Guid& participant) const {
  std::vector<std::string> out;
  const auto it = participants_.find(prefix_of(participant));
  if (it == participants_.end()) return out;
  for (const auto& n : it->second.nodes) out.push_back(fully_qualified(n.ns, n.name));
  return out;
}

std::string RosGraph::node_of(const Guid& endpoint) const {
  // An endpoint belongs to its own participant: only that one's nodes can claim it.
  const auto it = participants_.find(prefix_of(endpoint));
  if (it == participants_.end()) return {};
  const Gid gid = gid_of(endpoint);
  for (const auto& n : it->second.nodes) {
    const auto has = [&](const std::vector<Gid>& gids) {
      return std::find(gids.begin(), gids.end(), gid) != gids.end();
    };
    if (has(n.readers) || has(n.writers)) return fully_qualified(n.ns, n.name);
  }
  return {};
}

}  // namespace duo::services::ros_discovery
