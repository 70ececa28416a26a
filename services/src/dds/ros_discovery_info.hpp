#pragma once
// A participant's writer and reader of ros_discovery_info (duo/services/ros_discovery.hpp), with
// rmw_fastrtps Humble's QoS, over the message types of idl/rmw_dds_common.

#include <spdlog/logger.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>

#include "duo/services/ros_discovery.hpp"

namespace duo::services {

class RosDiscoveryInfo : public eprosima::fastdds::dds::DataReaderListener {
 public:
  //! Called on a DDS thread with each message another participant published.
  using OnInfo = std::function<void(const ros_discovery::ParticipantEntities&)>;

  //! How the message is registered on the participant: `kTyped` with its generated type
  //! support; `kRaw` with the raw one (raw_type_support.hpp), serialized here, on a participant
  //! of raw endpoints, where the typed one would be handed the raw readers' buffers of
  //! ros_discovery_info (`duo topic echo ros_discovery_info`).
  enum class Registration { kTyped, kRaw };

  //! Throws std::runtime_error when DDS refuses the topic, the writer or the reader.
  RosDiscoveryInfo(eprosima::fastdds::dds::DomainParticipant* participant,
                   eprosima::fastdds::dds::Publisher* publisher,
                   eprosima::fastdds::dds::Subscriber* subscriber, spdlog::logger& log,
                   Registration registration, OnInfo on_info);
  //! Deletes the writer, the reader and the topic (before their participant goes).
  ~RosDiscoveryInfo() override;
  RosDiscoveryInfo(const RosDiscoveryInfo&) = delete;
  RosDiscoveryInfo& operator=(const RosDiscoveryInfo&) = delete;

  void publish(const ros_discovery::ParticipantEntities& info);

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_;
  eprosima::fastdds::dds::Subscriber* subscriber_;
  spdlog::logger& log_;
  OnInfo on_info_;
  Registration registration_;
  ros_discovery::Gid own_{};
  eprosima::fastdds::dds::Topic* topic_{nullptr};
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
};

}  // namespace duo::services
