#pragma once
// The DDS entities one Node owns, shared by its endpoints (which keep it alive).

#include <spdlog/logger.h>

#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "authentication_watch.hpp"
#include "duo/services/graph.hpp"
#include "duo/services/node.hpp"
#include "duo/services/ros_discovery.hpp"
#include "ros_discovery_info.hpp"

namespace duo::services {

class NodeCore : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  //! `raw_types`: a participant of raw endpoints (Node::raw_core), which registers every type,
  //! ros_discovery_info's too, with the raw type support.
  explicit NodeCore(const NodeOptions& options, bool raw_types = false);
  ~NodeCore() override;

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  spdlog::logger& log() const { return *log_; }
  const NodeOptions& options() const { return options_; }
  std::string fully_qualified_name() const;

  //! One Topic per name per participant, shared by the endpoints that use it.
  eprosima::fastdds::dds::Topic* acquire_topic(const std::string& name,
                                               eprosima::fastdds::dds::TypeSupport type);
  void release_topic(eprosima::fastdds::dds::Topic* topic);

  //! This participant's readers and writers, as ros_discovery_info announces them: each change
  //! republishes it, as rmw_fastrtps does when a node's endpoint is created or destroyed.
  void add_local_endpoint(const Guid& guid, bool writer);
  void remove_local_endpoint(const Guid& guid);

  //! Until when a reliable writer being deleted now may wait for its readers' acknowledgments:
  //! `window` from now, unless a window opened by a writer deleted just before is still open.
  //! The writers a node deletes together (its shutdown) so share one window instead of each
  //! waiting out its own for a reader that died.
  std::chrono::steady_clock::time_point leave_deadline(std::chrono::milliseconds window);

  GraphSnapshot graph() const;
  //! Names the remote endpoints on `dds_topic` (of the other kind: readers for a writer)
  //! whose reliability differs from `reliable`: who a QoS event is about.
  std::string describe_peers(const std::string& dds_topic, bool want_writers) const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  //! A remote participant that failed authentication (DDS Security): logged, and dropped from
  //! the graph. Fast DDS's name, camelCase, under HAVE_SECURITY.
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

 private:
  //! Sets `qos`'s participant id to the lowest one whose shared-memory ports no killed process
  //! left behind, unless the profile chose one (participant_id.hpp says why).
  void choose_participant_id(eprosima::fastdds::dds::DomainParticipantQos& qos) const;

  struct TopicEntry {
    eprosima::fastdds::dds::Topic* topic{nullptr};
    int users{0};
  };
  struct RemoteParticipant {
    std::string name;
    //! One of ours (its user data names its node): our participant names say who it is. The
    //! others' nodes, when they are ROS 2's, come from their ros_discovery_info.
    bool ours{false};
    //! A ROS 2 participant (its user data has ROS 2's "enclave=" and no node name): it is the
    //! nodes it announces, none until it has.
    bool ros{false};
  };
  struct RemoteEndpoint {
    GraphEndpoint info;
    eprosima::fastrtps::rtps::GuidPrefix_t participant;
  };
  std::string participant_name(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;
  //! The node an endpoint belongs to: its participant's name, or for another implementation's
  //! ROS 2 participant the node that announced the endpoint. graph_mutex_ held.
  std::string owner_name(const eprosima::fastrtps::rtps::GUID_t& endpoint) const;
  void publish_entities();  // local_mutex_ held

  NodeOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  eprosima::fastdds::dds::DomainParticipant* participant_{nullptr};
  eprosima::fastdds::dds::Publisher* publisher_{nullptr};
  eprosima::fastdds::dds::Subscriber* subscriber_{nullptr};
  std::mutex topics_mutex_;
  std::map<std::string, TopicEntry> topics_;
  std::mutex leave_mutex_;
  std::chrono::steady_clock::time_point leave_deadline_{};
  mutable std::mutex graph_mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, RemoteParticipant> participants_;
  std::map<eprosima::fastrtps::rtps::GUID_t, RemoteEndpoint> endpoints_;
  //! The participants refused by authentication, with the name they claimed.
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> refused_;
  ros_discovery::RosGraph ros_graph_;
  std::mutex local_mutex_;
  std::vector<Guid> local_readers_;
  std::vector<Guid> local_writers_;
  //! With DDS Security: the discovered participants not yet authenticated (locked after
  //! graph_mutex_, never before).
  std::unique_ptr<AuthenticationWatch> authentication_;
  std::unique_ptr<RosDiscoveryInfo> ros_info_;  // made last, deleted first
};

}  // namespace duo::services
