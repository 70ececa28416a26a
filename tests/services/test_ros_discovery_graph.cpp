// Node::graph() with a ROS 2 participant as rmw_fastrtps Humble makes one (a bare Fast DDS
// participant named after its enclave, user data "enclave=/;", announcing its node on
// ros_discovery_info): the graph lists that node, not the participant, and names it as the
// owner of the endpoints it announced. Without Cyclone DDS, beside tests/ros2_interop.
#include <gtest/gtest.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "duo/msgs/typesupport.hpp"
#include "duo/services/node.hpp"
#include "duo/services/ros_discovery.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/wait.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
using duo::services::GraphSnapshot;
using duo::services::Node;
using namespace std::chrono_literals;

duo::services::Guid to_guid(const eprosima::fastrtps::rtps::GUID_t& g) {
  duo::services::Guid out;
  std::copy_n(g.guidPrefix.value, 12, out.bytes.begin());
  std::copy_n(g.entityId.value, 4, out.bytes.begin() + 12);
  return out;
}

// rmw_fastrtps Humble's participant: named after its enclave, which its user data carries.
class RmwLikeParticipant {
 public:
  explicit RmwLikeParticipant(int domain) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name("/");
    const std::string user = "enclave=/;";
    qos.user_data().data_vec(
        std::vector<eprosima::fastrtps::rtps::octet>(user.begin(), user.end()));
    participant_ = factory->create_participant(domain, qos);
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::TypeSupport header(new std_msgs::msg::HeaderPubSubType());
    header.register_type(participant_);
    dds::TypeSupport info(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType());
    info.register_type(participant_);
    chatter_ =
        participant_->create_topic("rt/chatter", header.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    discovery_ = participant_->create_topic("ros_discovery_info", info.get_type_name(),
                                            dds::TOPIC_QOS_DEFAULT);
    chatter_writer_ = publisher_->create_datawriter(chatter_, dds::DATAWRITER_QOS_DEFAULT);
    dds::DataWriterQos wq = dds::DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    wq.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    wq.history().depth = 1;
    info_writer_ = publisher_->create_datawriter(discovery_, wq);
  }
  ~RmwLikeParticipant() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  bool ok() const { return chatter_writer_ != nullptr && info_writer_ != nullptr; }
  duo::services::Guid chatter_writer() const { return to_guid(chatter_writer_->guid()); }

  //! Announces one node, /ros_side/talker, with the chatter writer (rmw's rmw_node.cpp and
  //! rmw_publisher.cpp would publish this after creating them).
  bool announce() {
    rmw_dds_common::msg::ParticipantEntitiesInfo m;
    m.gid().data(duo::services::ros_discovery::gid_of(to_guid(participant_->guid())));
    rmw_dds_common::msg::NodeEntitiesInfo node;
    node.node_namespace("/ros_side");
    node.node_name("talker");
    rmw_dds_common::msg::Gid gid;
    gid.data(duo::services::ros_discovery::gid_of(chatter_writer()));
    node.writer_gid_seq().push_back(gid);
    m.node_entities_info_seq().push_back(node);
    return info_writer_->write(&m);
  }

 private:
  dds::DomainParticipant* participant_{nullptr};
  dds::Publisher* publisher_{nullptr};
  dds::Topic* chatter_{nullptr};
  dds::Topic* discovery_{nullptr};
  dds::DataWriter* chatter_writer_{nullptr};
  dds::DataWriter* info_writer_{nullptr};
};

bool has_participant(const GraphSnapshot& g, const std::string& name) {
  return std::any_of(g.participants.begin(), g.participants.end(),
                     [&](const auto& p) { return p.name == name; });
}

const duo::services::GraphEndpoint* chatter(const GraphSnapshot& g) {
  for (const auto& e : g.endpoints) {
    if (e.topic == "rt/chatter" && e.writer) return &e;
  }
  return nullptr;
}

TEST(RosDiscoveryGraph, ARos2ParticipantIsTheNodeItAnnouncesAndOwnsItsEndpoints) {
  duo::test::DomainLease domain;
  Node observer("observer", "/test", domain.id());
  Node peer("peer", "/test", domain.id());
  RmwLikeParticipant ros(domain.id());
  ASSERT_TRUE(ros.ok());

  // Before its announcement: its endpoint is seen, but neither it ("/") nor a node is listed.
  // Ours are still listed by participant name.
  ASSERT_TRUE(duo::test::wait_until(
      [&] {
        const auto g = observer.graph();
        return chatter(g) != nullptr && has_participant(g, "/test/peer");
      },
      10s));
  GraphSnapshot g = observer.graph();
  EXPECT_FALSE(has_participant(g, "/"));
  EXPECT_FALSE(has_participant(g, "/ros_side/talker"));

  ASSERT_TRUE(ros.announce());
  ASSERT_TRUE(duo::test::wait_until(
      [&] { return has_participant(observer.graph(), "/ros_side/talker"); }, 10s));
  g = observer.graph();
  EXPECT_FALSE(has_participant(g, "/"));
  const auto* e = chatter(g);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->guid, ros.chatter_writer());
  EXPECT_EQ(e->participant, "/ros_side/talker");
}

}  // namespace
