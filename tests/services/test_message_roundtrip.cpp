// Every message type crosses DDS with all its fields intact, under the exact ROS 2 type name.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "UnboundedDuoPlanPubSubTypes.h"
#include "duo/msgs/typesupport.hpp"
#include "duo/services/node.hpp"
#include "duo/services/ros_discovery.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/wait.hpp"
#include "every_type.hpp"
#include "message_fill.hpp"

namespace {

using namespace std::chrono_literals;
using duo::services::Node;
using duo::services::QosProfile;

template <typename T>
class MessageRoundTrip : public ::testing::Test {};
TYPED_TEST_SUITE(MessageRoundTrip, duo::test::EveryMessageType);

TYPED_TEST(MessageRoundTrip, SerialisesEveryField) {
  using T = TypeParam;
  typename duo::msgs::PubSubTypeOf<T>::type type;
  T original;
  duo::test::Filler(7).fill(original);
  ASSERT_NE(original, T{}) << "the filler left the message at its defaults";

  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(&original)());
  ASSERT_TRUE(type.serialize(&original, &payload));
  T decoded;
  ASSERT_TRUE(type.deserialize(&payload, &decoded));
  EXPECT_EQ(decoded, original);
}

TYPED_TEST(MessageRoundTrip, CrossesDdsBetweenTwoParticipants) {
  using T = TypeParam;
  duo::test::DomainLease domain;
  Node sender("sender", "/test", domain.id());
  Node receiver("receiver", "/test", domain.id());
  auto sub = receiver.template create_subscription<T>("roundtrip", QosProfile::reliable(5));
  auto pub = sender.template create_publisher<T>("roundtrip", QosProfile::reliable(5));
  ASSERT_TRUE(pub->wait_for_subscribers(1, 5s));
  ASSERT_TRUE(sub->wait_for_publishers(1, 5s));

  T original;
  duo::test::Filler(11).fill(original);
  ASSERT_TRUE(pub->publish(original));
  ASSERT_TRUE(duo::test::wait_until([&] { return sub->received() > 0; }, 5s));
  EXPECT_EQ(*sub->latest(), original);
}

// Type and topic names are what a ROS 2 node uses: a mismatch is silent in DDS, so pin them.
TEST(RosNaming, TypeNamesAreRos2Names) {
  using duo::msgs::PubSubTypeOf;
  EXPECT_STREQ(PubSubTypeOf<sensor_msgs::msg::JointState>::type().getName(),
               "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(PubSubTypeOf<nav_msgs::msg::Odometry>::type().getName(),
               "nav_msgs::msg::dds_::Odometry_");
  EXPECT_STREQ(PubSubTypeOf<nav_msgs::msg::Path>::type().getName(), "nav_msgs::msg::dds_::Path_");
  EXPECT_STREQ(PubSubTypeOf<nav_msgs::msg::OccupancyGrid>::type().getName(),
               "nav_msgs::msg::dds_::OccupancyGrid_");
  EXPECT_STREQ(PubSubTypeOf<geometry_msgs::msg::PoseStamped>::type().getName(),
               "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_STREQ(PubSubTypeOf<std_msgs::msg::Header>::type().getName(),
               "std_msgs::msg::dds_::Header_");
  EXPECT_STREQ(PubSubTypeOf<builtin_interfaces::msg::Time>::type().getName(),
               "builtin_interfaces::msg::dds_::Time_");
  EXPECT_STREQ(PubSubTypeOf<duo_msgs::msg::WheelTorque>::type().getName(),
               "duo_msgs::msg::dds_::WheelTorque_");
  // ros_discovery_info's, and ros_discovery.hpp's copy of it, which the middleware registers.
  EXPECT_STREQ(PubSubTypeOf<rmw_dds_common::msg::ParticipantEntitiesInfo>::type().getName(),
               "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_");
  EXPECT_STREQ(PubSubTypeOf<rmw_dds_common::msg::ParticipantEntitiesInfo>::type().getName(),
               duo::services::ros_discovery::kType);
  EXPECT_STREQ(PubSubTypeOf<duo_msgs::srv::PlanTask_Request>::type().getName(),
               "duo_msgs::srv::dds_::PlanTask_Request_");
  EXPECT_STREQ(PubSubTypeOf<duo_msgs::srv::PlanTask_Response>::type().getName(),
               "duo_msgs::srv::dds_::PlanTask_Response_");
}

TEST(RosNaming, TopicAndServiceNamesFollowTheRos2Mapping) {
  EXPECT_EQ(duo::services::topic_to_dds("/duo/left/odom"), "rt/duo/left/odom");
  EXPECT_EQ(duo::services::dds_to_topic("rt/duo/left/odom"), "/duo/left/odom");
  EXPECT_EQ(duo::services::dds_to_topic("DCPSParticipant"), "");
  EXPECT_EQ(duo::services::service_request_topic("/duo/plan"), "rq/duo/planRequest");
  EXPECT_EQ(duo::services::service_reply_topic("/duo/plan"), "rr/duo/planReply");
}

TEST(RosNaming, NodeResolvesRelativeAbsoluteAndPrivateNames) {
  duo::test::DomainLease domain;
  Node node("bridge", "/duo/left", domain.id());
  EXPECT_EQ(node.fully_qualified_name(), "/duo/left/bridge");
  EXPECT_EQ(node.resolve("odom"), "/duo/left/odom");
  EXPECT_EQ(node.resolve("/duo/stop"), "/duo/stop");
  EXPECT_EQ(node.resolve("~/status"), "/duo/left/bridge/status");
  EXPECT_THROW(node.resolve("bad name"), std::invalid_argument);
  EXPECT_THROW(node.resolve("/duo//x"), std::invalid_argument);
  EXPECT_THROW(Node("9lives", "/", domain.id()), std::invalid_argument);
}

TEST(Graph, NodesSeeEachOtherByName) {
  duo::test::DomainLease domain;
  Node a("controller", "/duo/left", domain.id());
  Node b("bridge", "/duo/right", domain.id());
  auto pub = b.create_publisher<nav_msgs::msg::Odometry>("odom", QosProfile::sensor());
  ASSERT_TRUE(duo::test::wait_until(
      [&] {
        const auto g = a.graph();
        bool node = false, topic = false;
        for (const auto& p : g.participants) node = node || p.name == "/duo/right/bridge";
        for (const auto& e : g.endpoints) {
          topic = topic || (e.topic == "rt/duo/right/odom" && e.writer &&
                            e.type == "nav_msgs::msg::dds_::Odometry_" &&
                            e.participant == "/duo/right/bridge");
        }
        return node && topic;
      },
      10s));
}

}  // namespace

namespace {

// cmake/RunFastddsgen.cmake: a count over a sequence's IDL bound neither serialises nor
// deserialises (the generated code alone would write it, and resize the sequence to whatever
// count a sample claims when reading).
template <typename T>
bool serialises(T message) {
  typename duo::msgs::PubSubTypeOf<T>::type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  return type.serialize(&message, &payload);
}

TEST(BoundedTypes, ASequenceOverItsBoundDoesNotSerialise) {
  duo_msgs::msg::ControllerStatus status;
  status.delta_x() = {1, 2, 3, 4};
  status.delta_m() = {1, 2, 3, 4};
  EXPECT_TRUE(serialises(status));
  status.delta_m().push_back(5);
  EXPECT_FALSE(serialises(status));

  duo_msgs::msg::DuoPlan plan;
  plan.left().resize(100000);
  plan.right().resize(100000);
  EXPECT_TRUE(serialises(plan));
  plan.right().resize(100001);
  EXPECT_FALSE(serialises(plan));
}

TEST(BoundedTypes, ASequenceOverItsBoundDoesNotDeserialise) {
  // Written by an unbounded copy of DuoPlan (tests/services/idl/UnboundedDuoPlan.idl).
  duo_test::msg::UnboundedDuoPlanPubSubType unbounded;
  duo_msgs::msg::DuoPlanPubSubType bounded;
  for (const std::size_t points : {100000u, 100001u}) {
    duo_test::msg::UnboundedDuoPlan sent;
    sent.left().resize(points);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(
        unbounded.getSerializedSizeProvider(&sent)());
    ASSERT_TRUE(unbounded.serialize(&sent, &payload));
    duo_msgs::msg::DuoPlan received;
    EXPECT_EQ(bounded.deserialize(&payload, &received), points <= 100000) << points;
    EXPECT_EQ(received.left().size(), points <= 100000 ? points : 0u) << points;
  }
}

TEST(BoundedTypes, TypesThatBoundTheirSequencesAreMarkedBounded) {
  using duo::msgs::PubSubTypeOf;
  static_assert(PubSubTypeOf<duo_msgs::msg::DuoPlan>::bounded);
  static_assert(PubSubTypeOf<duo_msgs::msg::ControllerStatus>::bounded);
  static_assert(!PubSubTypeOf<duo_msgs::msg::Stop>::bounded);  // no sequence at all
  static_assert(!PubSubTypeOf<sensor_msgs::msg::JointState>::bounded);
  // The payload a bounded type's readers keep: its maximum size, a plan of 2 x 100 000 points.
  EXPECT_GT(PubSubTypeOf<duo_msgs::msg::DuoPlan>::type().m_typeSize, 2u * 100000 * 32);
}

}  // namespace
