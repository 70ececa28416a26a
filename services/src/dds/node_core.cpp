#include "node_core.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <typeinfo>

#include "convert.hpp"
#include "dds_profile.hpp"
#include "duo/common/log.hpp"
#include "participant_id.hpp"
#include "participant_security.hpp"
#include "security_log.hpp"

namespace duo::services {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {
constexpr std::uint32_t kShmHealthCheckMs = 200;
// The highest domain id the RTPS port mapping allows (and app.cpp's --domain accepts).
constexpr dds::DomainId_t kMaxDomainId = 232;

std::string prefix_string(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream os;
  os << prefix;
  return os.str();
}

std::string guid_string(const rtps::GUID_t& guid) {
  std::ostringstream os;
  os << guid;
  return os.str();
}

// Whether a participant's user data has `key` ("name=") among its ';'-separated key=value
// pairs: ours have "name=" (NodeCore's constructor), ROS 2's only "enclave=".
bool has_key(const std::vector<rtps::octet>& user_data, const std::string& key) {
  const std::string text(user_data.begin(), user_data.end());
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = text.find(';', start);
    if (text.compare(start, key.size(), key) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}
// The participant ids of this process's participants, of every domain: the last four bytes of
// their GUID prefix (Fast DDS's guid_prefix_create), whoever created them.
std::set<std::uint32_t> ids_in_this_process() {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  std::set<std::uint32_t> ids;
  for (dds::DomainId_t domain = 0; domain <= kMaxDomainId; ++domain) {
    for (const auto* participant : factory->lookup_participants(domain)) {
      const auto& prefix = participant->guid().guidPrefix.value;
      ids.insert(std::uint32_t(prefix[8]) | std::uint32_t(prefix[9]) << 8 |
                 std::uint32_t(prefix[10]) << 16 | std::uint32_t(prefix[11]) << 24);
    }
  }
  return ids;
}
}  // namespace

NodeCore::NodeCore(const NodeOptions& options, bool raw_types)
    : options_(options), log_(log::get("dds")) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Start from the default profile so the process's XML (--dds-profile, DUO_DDS_PROFILE, the
  // machine's: deploy/dds/) can set transports and discovery servers.
  apply_dds_profile();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(fully_qualified_name());
  // ROS 2 puts the enclave in user data; we also put the node's name and namespace there so
  // any DDS tool can tell who a participant is.
  const std::string user = "enclave=/;name=" + options_.name + ";namespace=" + options_.ns + ";";
  qos.user_data().data_vec(std::vector<rtps::octet>(user.begin(), user.end()));
  // A process that dies without saying goodbye is noticed within the lease.
  const double lease = std::chrono::duration<double>(options_.lease_duration).count();
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(lease);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(lease / 4.0);

  // Shared memory between processes of one machine, UDP between machines, as the builtin
  // transports, but with a short SHM port health check: with the default (1 s) a writer whose
  // reader process was killed can block for a second, which would stall a controller's loop
  // when a bridge or a monitor dies. A deployment XML that sets its own transports wins.
  if (qos.transport().use_builtin_transports) {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->healthy_check_timeout_ms(kShmHealthCheckMs);
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(shm);
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }

  // Last: it looks at the discovery protocol the profile chose.
  apply_dds_security(qos, fully_qualified_name(), options_.domain_id);
  if (dds_security_on()) authentication_ = std::make_unique<AuthenticationWatch>(log_);

  {
    // One node at a time per process, so two of ours never choose the same free id.
    static std::mutex creating;
    std::lock_guard lock(creating);
    choose_participant_id(qos);
    participant_ =
        factory->create_participant(options_.domain_id, qos, this, dds::StatusMask::none());
  }
  if (participant_ == nullptr) {
    const std::string what = "could not create the DDS participant of " + fully_qualified_name() +
                             " on domain " + std::to_string(options_.domain_id);
    dds::Log::Flush();  // Fast DDS's lines (its own thread's) before our one line
    // The identity was checked first; what Fast DDS still refuses is in its SECURITY lines.
    if (dds_security_on()) throw std::invalid_argument(what + ": Fast DDS refused its identity");
    throw std::runtime_error(what);
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("could not create the DDS publisher/subscriber of " +
                             fully_qualified_name());
  }
  ros_info_ = std::make_unique<RosDiscoveryInfo>(
      participant_, publisher_, subscriber_, *log_,
      raw_types ? RosDiscoveryInfo::Registration::kRaw : RosDiscoveryInfo::Registration::kTyped,
      [this](const ros_discovery::ParticipantEntities& info) {
        std::lock_guard lock(graph_mutex_);
        ros_graph_.update(info);
      });
  {
    std::lock_guard lock(local_mutex_);
    publish_entities();
  }
  log_->debug("node {} joined domain {}", fully_qualified_name(), options_.domain_id);
}

void NodeCore::choose_participant_id(dds::DomainParticipantQos& qos) const {
  auto& wire = qos.wire_protocol();
  if (wire.participant_id >= 0) return;  // a profile's own choice stands
  const auto& port = wire.port;
  const participant_id::PortMapping mapping{port.portBase, port.domainIDGain,
                                            port.participantIDGain, port.offsetd1, port.offsetd3};
  if (const auto id =
          participant_id::first_clear_id(mapping, options_.domain_id, ids_in_this_process())) {
    wire.participant_id = static_cast<std::int32_t>(*id);
    return;
  }
  log_->warn(
      "every participant id of domain {} has shared-memory ports in use or left by a killed "
      "process; Fast DDS chooses one, which may hear nothing from this machine's programs "
      "(docs/middleware.md)",
      options_.domain_id);
}

NodeCore::~NodeCore() {
  if (participant_ == nullptr) return;
  ros_info_.reset();
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  authentication_.reset();  // after the participant: no callback can reach it now
}

std::string NodeCore::fully_qualified_name() const {
  if (options_.ns.empty() || options_.ns == "/") return "/" + options_.name;
  return options_.ns + "/" + options_.name;
}

dds::Topic* NodeCore::acquire_topic(const std::string& name, dds::TypeSupport type) {
  std::lock_guard lock(topics_mutex_);
  auto& entry = topics_[name];
  if (entry.topic == nullptr) {
    const std::string type_name = type.get_type_name();
    const dds::TypeSupport registered = participant_->find_type(type_name);
    if (registered.empty()) {
      if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("could not register DDS type " + type_name);
      }
    } else if (typeid(*registered.get()) != typeid(*type.get())) {
      // One name, two type supports (raw and typed): the endpoint would be handed the other's
      // samples. The raw endpoints have a participant of their own so that this cannot happen.
      throw std::runtime_error("DDS type " + type_name +
                               " is registered on this participant with another type support");
    }
    entry.topic = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
    if (entry.topic == nullptr) {
      topics_.erase(name);
      throw std::runtime_error("could not create DDS topic " + name + " of type " + type_name +
                               " (is the name used with another type?)");
    }
  }
  ++entry.users;
  return entry.topic;
}

void NodeCore::release_topic(dds::Topic* topic) {
  std::lock_guard lock(topics_mutex_);
  for (auto it = topics_.begin(); it != topics_.end(); ++it) {
    if (it->second.topic != topic) continue;
    if (--it->second.users == 0) {
      participant_->delete_topic(topic);
      topics_.erase(it);
    }
    return;
  }
}

void NodeCore::add_local_endpoint(const Guid& guid, bool writer) {
  std::lock_guard lock(local_mutex_);
  (writer ? local_writers_ : local_readers_).push_back(guid);
  publish_entities();
}

void NodeCore::remove_local_endpoint(const Guid& guid) {
  std::lock_guard lock(local_mutex_);
  for (auto* list : {&local_readers_, &local_writers_}) {
    list->erase(std::remove(list->begin(), list->end(), guid), list->end());
  }
  publish_entities();
}

void NodeCore::publish_entities() {
  ros_info_->publish(ros_discovery::participant_entities(
      to_guid(participant_->guid()), options_.ns, options_.name, local_readers_, local_writers_));
}

std::string NodeCore::participant_name(const rtps::GuidPrefix_t& prefix) const {
  const auto it = participants_.find(prefix);
  if (it != participants_.end() && !it->second.name.empty()) return it->second.name;
  std::ostringstream os;
  os << prefix;
  return "participant " + os.str();
}

std::string NodeCore::owner_name(const rtps::GUID_t& endpoint) const {
  const auto it = participants_.find(endpoint.guidPrefix);
  if (it != participants_.end() && !it->second.ours) {
    if (std::string node = ros_graph_.node_of(to_guid(endpoint)); !node.empty()) return node;
  }
  return participant_name(endpoint.guidPrefix);
}

void NodeCore::on_participant_discovery(dds::DomainParticipant* participant,
                                        rtps::ParticipantDiscoveryInfo&& info) {
  std::lock_guard lock(graph_mutex_);
  const auto prefix = info.info.m_guid.guidPrefix;
  using S = rtps::ParticipantDiscoveryInfo;
  if (info.status == S::DISCOVERED_PARTICIPANT || info.status == S::CHANGED_QOS_PARTICIPANT) {
    const auto& user_data = info.info.m_userData.data_vec();
    const bool ours = has_key(user_data, "name=");
    participants_[prefix] = {info.info.m_participantName.to_string(), ours,
                             !ours && has_key(user_data, "enclave=")};
    // Fast DDS may announce this participant to itself: it never authenticates with itself.
    const bool self = participant != nullptr && participant->guid().guidPrefix == prefix;
    if (authentication_ && info.status == S::DISCOVERED_PARTICIPANT && !self) {
      SecurityLog::remember(prefix_string(prefix), participants_[prefix].name);
      authentication_->discovered(prefix_string(prefix), participants_[prefix].name);
    }
  } else {
    const std::string name = participant_name(prefix);
    log_->debug("{} left the domain ({})", name,
                info.status == S::DROPPED_PARTICIPANT ? "lease expired" : "said goodbye");
    participants_.erase(prefix);
    if (authentication_) {
      authentication_->left(prefix_string(prefix));
      SecurityLog::remember(prefix_string(prefix), "");
      refused_.erase(prefix);
    }
    ros_graph_.remove(to_guid(info.info.m_guid));
    for (auto it = endpoints_.begin(); it != endpoints_.end();) {
      it = it->second.participant == prefix ? endpoints_.erase(it) : std::next(it);
    }
  }
}

void NodeCore::onParticipantAuthentication(dds::DomainParticipant*,
                                           rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
    std::lock_guard lock(graph_mutex_);
    if (authentication_) authentication_->authenticated(prefix_string(info.guid.guidPrefix));
    return;
  }
  std::string name;
  bool first = false;
  {
    std::lock_guard lock(graph_mutex_);
    const auto prefix = info.guid.guidPrefix;
    const auto known = refused_.find(prefix);
    first = known == refused_.end();
    name = first ? participant_name(prefix) : known->second;
    refused_[prefix] = name;
    if (authentication_) authentication_->authenticated(prefix_string(prefix));  // told below
    // Discovery announced it before the handshake; it is no part of the graph.
    participants_.erase(prefix);
  }
  // A peer whose certificate fails retries its handshake every second: say it once.
  log_->log(first ? spdlog::level::warn : spdlog::level::debug,
            "refused participant {} (\"{}\"): it did not authenticate (no certificate, or one not "
            "issued by this keystore's identity CA)",
            prefix_string(info.guid.guidPrefix), name);
}

namespace {
std::optional<std::chrono::nanoseconds> duration_of(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return std::nullopt;
  return std::chrono::nanoseconds(d.to_ns());
}

// A discovered reader's or writer's proxy data, as our graph keeps it.
template <typename ProxyData>
GraphEndpoint endpoint_of(const ProxyData& d, bool writer) {
  GraphEndpoint e;
  e.topic = d.topicName().to_string();
  e.type = d.typeName().to_string();
  e.guid = to_guid(d.guid());
  e.writer = writer;
  e.reliable = d.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
  e.transient_local = d.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS;
  using L = GraphEndpoint::Liveliness;
  switch (d.m_qos.m_liveliness.kind) {
    case dds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS:
      e.liveliness = L::kManualByParticipant;
      break;
    case dds::MANUAL_BY_TOPIC_LIVELINESS_QOS:
      e.liveliness = L::kManualByTopic;
      break;
    default:
      e.liveliness = L::kAutomatic;
      break;
  }
  e.liveliness_lease = duration_of(d.m_qos.m_liveliness.lease_duration);
  e.deadline = duration_of(d.m_qos.m_deadline.period);
  e.lifespan = duration_of(d.m_qos.m_lifespan.duration);
  return e;
}
}  // namespace

void NodeCore::on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  std::lock_guard lock(graph_mutex_);
  if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) {
    endpoints_.erase(info.info.guid());
  } else {
    endpoints_[info.info.guid()] = {endpoint_of(info.info, false), info.info.guid().guidPrefix};
  }
}

void NodeCore::on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  std::lock_guard lock(graph_mutex_);
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
    endpoints_.erase(info.info.guid());
  } else {
    endpoints_[info.info.guid()] = {endpoint_of(info.info, true), info.info.guid().guidPrefix};
  }
}

std::chrono::steady_clock::time_point NodeCore::leave_deadline(std::chrono::milliseconds window) {
  std::lock_guard lock(leave_mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (leave_deadline_ <= now) leave_deadline_ = now + window;
  return leave_deadline_;
}

GraphSnapshot NodeCore::graph() const {
  std::lock_guard lock(graph_mutex_);
  GraphSnapshot g;
  for (const auto& [prefix, p] : participants_) {
    std::ostringstream os;
    os << prefix;
    // Not yet authenticated (DDS Security): maybe never; it is no part of the graph until then.
    if (authentication_ && authentication_->pending(os.str())) continue;
    // A ROS 2 participant is the nodes it announced (none, maybe, or not yet), as `ros2 node
    // list` has it; so is another participant that announced some.
    rtps::GUID_t guid(prefix, rtps::c_EntityId_RTPSParticipant);
    if (p.ros || (!p.ours && ros_graph_.knows(to_guid(guid)))) {
      for (const auto& node : ros_graph_.nodes_of(to_guid(guid))) {
        g.participants.push_back({node, os.str()});
      }
    } else {
      g.participants.push_back({p.name, os.str()});
    }
  }
  for (const auto& [guid, e] : endpoints_) {
    GraphEndpoint out = e.info;
    out.participant = owner_name(guid);
    g.endpoints.push_back(std::move(out));
  }
  return g;
}

std::string NodeCore::describe_peers(const std::string& dds_topic, bool want_writers) const {
  std::lock_guard lock(graph_mutex_);
  std::string out;
  for (const auto& [guid, e] : endpoints_) {
    if (e.info.topic != dds_topic || e.info.writer != want_writers) continue;
    if (!out.empty()) out += ", ";
    out += owner_name(guid) + " (" + (e.info.reliable ? "reliable" : "best effort") + ", " +
           (e.info.transient_local ? "transient local" : "volatile") + ", " + guid_string(guid) +
           ")";
  }
  return out.empty() ? "an undiscovered peer" : out;
}

}  // namespace duo::services
