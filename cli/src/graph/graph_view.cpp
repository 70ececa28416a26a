#include "graph/graph_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

namespace duo::cli::graph {

using services::GraphEndpoint;
using services::GraphSnapshot;

namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
bool ends_with(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}

constexpr const char* kRawSuffix = "_raw";
constexpr const char* kUnknownName = "_NODE_NAME_UNKNOWN_";  // ros2's words for a foreign one
constexpr const char* kUnknownNamespace = "_NODE_NAMESPACE_UNKNOWN_";

std::set<std::string> participant_names(const GraphSnapshot& graph) {
  std::set<std::string> names;
  for (const auto& p : graph.participants) {
    if (!p.name.empty()) names.insert(p.name);
  }
  return names;
}

std::string node_of(const std::string& participant, const std::set<std::string>& names) {
  if (names.count(participant) == 0) return {};
  if (ends_with(participant, kRawSuffix)) {
    const std::string base = participant.substr(0, participant.size() - 4);
    if (names.count(base) != 0) return base;
  }
  return participant;
}

// A service name from its request topic: "rq/duo/planRequest" -> "/duo/plan"; empty if not one.
std::string service_of_request_topic(const std::string& dds_topic) {
  if (!starts_with(dds_topic, "rq/") || !ends_with(dds_topic, "Request")) return {};
  if (dds_topic.size() <= 3 + 7) return {};
  return dds_topic.substr(2, dds_topic.size() - 2 - 7);
}

std::string join(const std::set<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

std::string duration_text(const std::optional<std::chrono::nanoseconds>& d) {
  return d ? fmt::format("{} nanoseconds", d->count()) : "Infinite";
}

const char* liveliness_text(GraphEndpoint::Liveliness l) {
  switch (l) {
    case GraphEndpoint::Liveliness::kManualByParticipant:
      return "MANUAL_BY_PARTICIPANT";
    case GraphEndpoint::Liveliness::kManualByTopic:
      return "MANUAL_BY_TOPIC";
    default:
      return "AUTOMATIC";
  }
}

// A finite bound is shorter than an infinite one.
bool shorter(const std::optional<std::chrono::nanoseconds>& a,
             const std::optional<std::chrono::nanoseconds>& b) {
  if (!a) return false;
  return !b || *a < *b;
}

std::string who(const GraphEndpoint& e, const std::set<std::string>& names) {
  const std::string node = node_of(e.participant, names);
  return fmt::format("{} {} (GID {})", e.writer ? "publisher" : "subscription",
                     node.empty() ? e.participant : node, gid_string(e.guid));
}

void append_endpoint(std::string& out, const GraphEndpoint& e, const std::set<std::string>& names) {
  const std::string node = node_of(e.participant, names);
  const NodeName n =
      node.empty() ? NodeName{kUnknownName, kUnknownNamespace} : split_node_name(node);
  out += fmt::format("Node name: {}\nNode namespace: {}\nTopic type: {}\nEndpoint type: {}\n",
                     n.name, n.ns, ros_type(e.type), e.writer ? "PUBLISHER" : "SUBSCRIPTION");
  out += fmt::format("GID: {}\nQoS profile:\n", gid_string(e.guid));
  out += fmt::format("  Reliability: {}\n", e.reliable ? "RELIABLE" : "BEST_EFFORT");
  out += "  History (Depth): UNKNOWN\n";
  out += fmt::format("  Durability: {}\n", e.transient_local ? "TRANSIENT_LOCAL" : "VOLATILE");
  out += fmt::format("  Lifespan: {}\n", duration_text(e.lifespan));
  out += fmt::format("  Deadline: {}\n", duration_text(e.deadline));
  out += fmt::format("  Liveliness: {}\n", liveliness_text(e.liveliness));
  out += fmt::format("  Liveliness lease duration: {}\n\n", duration_text(e.liveliness_lease));
}

}  // namespace

std::string ros_type(const std::string& dds_type) {
  // pkg::msg::dds_::Type_ (also nested namespaces before dds_)
  const std::string marker = "::dds_::";
  const auto at = dds_type.rfind(marker);
  if (at == std::string::npos || !ends_with(dds_type, "_")) return dds_type;
  std::string head = dds_type.substr(0, at);
  std::string name = dds_type.substr(at + marker.size());
  name.pop_back();
  if (head.empty() || name.empty() || name.find("::") != std::string::npos) return dds_type;
  for (auto p = head.find("::"); p != std::string::npos; p = head.find("::", p + 1)) {
    head.replace(p, 2, "/");
  }
  return head + "/" + name;
}

std::string ros_service_type(const std::string& dds_request_type) {
  std::string t = ros_type(dds_request_type);
  if (t != dds_request_type && ends_with(t, "_Request")) t.erase(t.size() - 8);
  return t;
}

NodeName split_node_name(const std::string& fully_qualified) {
  const auto slash = fully_qualified.rfind('/');
  if (slash == std::string::npos) return {fully_qualified, "/"};
  const std::string ns = fully_qualified.substr(0, slash);
  return {fully_qualified.substr(slash + 1), ns.empty() ? "/" : ns};
}

std::string node_of(const std::string& participant, const GraphSnapshot& graph) {
  return node_of(participant, participant_names(graph));
}

std::vector<std::string> node_list(const GraphSnapshot& graph) {
  const auto names = participant_names(graph);
  std::set<std::string> nodes;
  for (const auto& n : names) {
    const std::string node = node_of(n, names);
    if (!starts_with(split_node_name(node).name, "_")) nodes.insert(node);
  }
  return {nodes.begin(), nodes.end()};
}

std::map<std::string, std::set<std::string>> topics(const GraphSnapshot& graph) {
  std::map<std::string, std::set<std::string>> out;
  for (const auto& e : graph.endpoints) {
    const std::string topic = services::dds_to_topic(e.topic);
    if (!topic.empty()) out[topic].insert(ros_type(e.type));
  }
  return out;
}

std::vector<std::string> incompatibilities(const GraphEndpoint& writer,
                                           const GraphEndpoint& reader) {
  std::vector<std::string> why;
  if (reader.reliable && !writer.reliable) {
    why.push_back("reliability: the subscription asks RELIABLE, the publisher offers BEST_EFFORT");
  }
  if (reader.transient_local && !writer.transient_local) {
    why.push_back(
        "durability: the subscription asks TRANSIENT_LOCAL, the publisher offers VOLATILE");
  }
  if (shorter(reader.deadline, writer.deadline)) {
    why.push_back(fmt::format("deadline: the subscription asks {}, the publisher offers {}",
                              duration_text(reader.deadline), duration_text(writer.deadline)));
  }
  if (static_cast<int>(reader.liveliness) > static_cast<int>(writer.liveliness)) {
    why.push_back(fmt::format("liveliness: the subscription asks {}, the publisher offers {}",
                              liveliness_text(reader.liveliness),
                              liveliness_text(writer.liveliness)));
  }
  if (shorter(reader.liveliness_lease, writer.liveliness_lease)) {
    why.push_back(fmt::format(
        "liveliness lease duration: the subscription asks {}, the publisher offers {}",
        duration_text(reader.liveliness_lease), duration_text(writer.liveliness_lease)));
  }
  return why;
}

std::string gid_string(const services::Guid& guid) {
  std::string out;
  for (const auto b : guid.bytes) out += fmt::format("{}{:02x}", out.empty() ? "" : ".", b);
  return out;
}

std::string format_topic_list(const GraphSnapshot& graph, bool with_types) {
  std::string out;
  for (const auto& [topic, types] : topics(graph)) {
    out += with_types ? fmt::format("{} [{}]\n", topic, join(types)) : topic + "\n";
  }
  return out;
}

std::optional<std::string> format_topic_info(const GraphSnapshot& graph, const std::string& topic,
                                             bool verbose) {
  const auto names = participant_names(graph);
  std::vector<GraphEndpoint> writers, readers;
  std::set<std::string> types;
  for (const auto& e : graph.endpoints) {
    if (services::dds_to_topic(e.topic) != topic) continue;
    (e.writer ? writers : readers).push_back(e);
    types.insert(ros_type(e.type));
  }
  if (writers.empty() && readers.empty()) return std::nullopt;
  const auto order = [&](const GraphEndpoint& a, const GraphEndpoint& b) {
    return std::tie(a.participant, a.guid) < std::tie(b.participant, b.guid);
  };
  std::sort(writers.begin(), writers.end(), order);
  std::sort(readers.begin(), readers.end(), order);

  std::string out = fmt::format("Type: {}\n", join(types));
  if (verbose) {
    out += fmt::format("\nPublisher count: {}\n\n", writers.size());
    for (const auto& w : writers) append_endpoint(out, w, names);
    out += fmt::format("Subscription count: {}\n\n", readers.size());
    for (const auto& r : readers) append_endpoint(out, r, names);
  } else {
    out += fmt::format("Publisher count: {}\nSubscription count: {}\n", writers.size(),
                       readers.size());
  }
  for (const auto& r : readers) {
    for (const auto& w : writers) {
      const auto why = incompatibilities(w, r);
      if (why.empty()) continue;
      std::string reasons;
      for (const auto& y : why) reasons += (reasons.empty() ? "" : "; ") + y;
      out += fmt::format("warning: incompatible QoS between {} and {}: {}\n", who(r, names),
                         who(w, names), reasons);
    }
  }
  return out;
}

std::optional<std::string> format_node_info(const GraphSnapshot& graph, const std::string& node) {
  const auto names = participant_names(graph);
  bool seen = false;
  for (const auto& n : names) seen = seen || node_of(n, names) == node;
  if (!seen) return std::nullopt;
  std::set<std::string> subscribers, publishers, servers, clients;
  for (const auto& e : graph.endpoints) {
    if (node_of(e.participant, names) != node) continue;
    if (const std::string topic = services::dds_to_topic(e.topic); !topic.empty()) {
      (e.writer ? publishers : subscribers).insert(topic + ": " + ros_type(e.type));
    } else if (const std::string service = service_of_request_topic(e.topic); !service.empty()) {
      // A server reads the requests, a client writes them (the rr/ halves say the same again).
      (e.writer ? clients : servers).insert(service + ": " + ros_service_type(e.type));
    }
  }
  std::string out = node + "\n";
  const auto section = [&](const char* title, const std::set<std::string>& items) {
    out += fmt::format("  {}:\n", title);
    for (const auto& i : items) out += "    " + i + "\n";
  };
  section("Subscribers", subscribers);
  section("Publishers", publishers);
  section("Service Servers", servers);
  section("Service Clients", clients);
  return out;
}

}  // namespace duo::cli::graph
