#include "ros_discovery_info.hpp"

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <stdexcept>

#include "convert.hpp"
#include "duo/services/raw_subscription.hpp"
#include "raw_type_support.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "type_support_impl.hpp"

namespace duo::services {

namespace dds = eprosima::fastdds::dds;
namespace msg = rmw_dds_common::msg;

namespace {

msg::Gid to_msg(const ros_discovery::Gid& gid) {
  msg::Gid m;
  m.data(gid);
  return m;
}

std::vector<msg::Gid> to_msg(const std::vector<ros_discovery::Gid>& gids) {
  std::vector<msg::Gid> out;
  for (const auto& g : gids) out.push_back(to_msg(g));
  return out;
}

std::vector<ros_discovery::Gid> from_msg(const std::vector<msg::Gid>& gids) {
  std::vector<ros_discovery::Gid> out;
  for (const auto& g : gids) out.push_back(g.data());
  return out;
}

msg::ParticipantEntitiesInfo to_msg(const ros_discovery::ParticipantEntities& info) {
  msg::ParticipantEntitiesInfo m;
  m.gid(to_msg(info.gid));
  for (const auto& n : info.nodes) {
    msg::NodeEntitiesInfo node;
    node.node_namespace(n.ns);
    node.node_name(n.name);
    node.reader_gid_seq(to_msg(n.readers));
    node.writer_gid_seq(to_msg(n.writers));
    m.node_entities_info_seq().push_back(std::move(node));
  }
  return m;
}

ros_discovery::ParticipantEntities from_msg(const msg::ParticipantEntitiesInfo& m) {
  ros_discovery::ParticipantEntities info;
  info.gid = m.gid().data();
  for (const auto& n : m.node_entities_info_seq()) {
    info.nodes.push_back({n.node_namespace(), n.node_name(), from_msg(n.reader_gid_seq()),
                          from_msg(n.writer_gid_seq())});
  }
  return info;
}

}  // namespace

RosDiscoveryInfo::RosDiscoveryInfo(dds::DomainParticipant* participant, dds::Publisher* publisher,
                                   dds::Subscriber* subscriber, spdlog::logger& log,
                                   Registration registration, OnInfo on_info)
    : participant_(participant),
      publisher_(publisher),
      subscriber_(subscriber),
      log_(log),
      on_info_(std::move(on_info)),
      registration_(registration),
      own_(ros_discovery::gid_of(to_guid(participant->guid()))) {
  dds::TypeSupport type = registration == Registration::kRaw
                              ? raw_type_support(ros_discovery::kType).impl().type
                              : dds::TypeSupport(new msg::ParticipantEntitiesInfoPubSubType());
  if (participant_->find_type(ros_discovery::kType).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("could not register DDS type ") + ros_discovery::kType);
  }
  topic_ = participant_->create_topic(ros_discovery::kTopic, ros_discovery::kType,
                                      dds::TOPIC_QOS_DEFAULT);
  if (topic_ == nullptr) {
    throw std::runtime_error(std::string("could not create DDS topic ") + ros_discovery::kTopic);
  }
  // rmw_fastrtps Humble (init_rmw_context_impl.cpp): reliable, transient local, keep last 1 for
  // the writer, so a participant that joins later gets each one's latest message; keep all for
  // the reader, since the topic has no key and several participants' messages can arrive
  // before one is taken.
  dds::DataWriterQos wq = publisher_->get_default_datawriter_qos();
  wq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  wq.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  wq.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  wq.history().depth = 1;
  writer_ = publisher_->create_datawriter(topic_, wq, nullptr, dds::StatusMask::none());
  dds::DataReaderQos rq = subscriber_->get_default_datareader_qos();
  rq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  rq.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  rq.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  reader_ = subscriber_->create_datareader(topic_, rq, this, dds::StatusMask::data_available());
  if (writer_ == nullptr || reader_ == nullptr) {
    if (writer_ != nullptr) publisher_->delete_datawriter(writer_);
    if (reader_ != nullptr) subscriber_->delete_datareader(reader_);
    participant_->delete_topic(topic_);
    throw std::runtime_error(std::string("could not create the writer and reader of ") +
                             ros_discovery::kTopic);
  }
}

RosDiscoveryInfo::~RosDiscoveryInfo() {
  reader_->set_listener(nullptr);
  subscriber_->delete_datareader(reader_);
  publisher_->delete_datawriter(writer_);
  participant_->delete_topic(topic_);
}

void RosDiscoveryInfo::publish(const ros_discovery::ParticipantEntities& info) {
  msg::ParticipantEntitiesInfo m = to_msg(info);
  bool written = false;
  if (registration_ == Registration::kRaw) {
    msg::ParticipantEntitiesInfoPubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
    RawSample raw;
    if (type.serialize(&m, &payload)) {
      raw.bytes.assign(payload.data, payload.data + payload.length);
      written = writer_->write(&raw);
    }
  } else {
    written = writer_->write(&m);
  }
  if (!written) log_.warn("write on {} failed", ros_discovery::kTopic);
}

void RosDiscoveryInfo::on_data_available(dds::DataReader* reader) {
  msg::ParticipantEntitiesInfo m;
  RawSample raw;
  dds::SampleInfo info;
  msg::ParticipantEntitiesInfoPubSubType type;
  const bool is_raw = registration_ == Registration::kRaw;
  while (reader->take_next_sample(is_raw ? static_cast<void*>(&raw) : &m, &info) ==
         ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (is_raw) {
      eprosima::fastrtps::rtps::SerializedPayload_t payload(
          static_cast<std::uint32_t>(raw.bytes.size()));
      std::copy(raw.bytes.begin(), raw.bytes.end(), payload.data);
      payload.length = static_cast<std::uint32_t>(raw.bytes.size());
      m = msg::ParticipantEntitiesInfo();
      if (!type.deserialize(&payload, &m)) {
        log_.warn("a {} sample that does not decode, {} bytes: left out", ros_discovery::kTopic,
                  raw.bytes.size());
        continue;
      }
    }
    // Our own participant's messages say what we know already (rmw's listener skips them too).
    if (m.gid().data() == own_) continue;
    on_info_(from_msg(m));
  }
}

}  // namespace duo::services
