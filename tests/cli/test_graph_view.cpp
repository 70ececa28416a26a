// The graph commands' DDS-free half (cli/src/graph/): names, the QoS rule and ros2cli's layout,
// on graphs made by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graph/graph_view.hpp"

namespace {

using duo::services::GraphEndpoint;
using duo::services::GraphSnapshot;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;
namespace graph = duo::cli::graph;

GraphEndpoint endpoint(const std::string& topic, const std::string& type,
                       const std::string& participant, bool writer, std::uint8_t id) {
  GraphEndpoint e;
  e.topic = topic;
  e.type = type;
  e.participant = participant;
  e.writer = writer;
  e.guid.bytes[0] = 0x01;
  e.guid.bytes[15] = id;
  return e;
}

TEST(GraphNames, DdsTypesBecomeRosTypes) {
  EXPECT_EQ(graph::ros_type("nav_msgs::msg::dds_::Odometry_"), "nav_msgs/msg/Odometry");
  EXPECT_EQ(graph::ros_type("duo_msgs::srv::dds_::PlanTask_Request_"),
            "duo_msgs/srv/PlanTask_Request");
  EXPECT_EQ(graph::ros_service_type("duo_msgs::srv::dds_::PlanTask_Request_"),
            "duo_msgs/srv/PlanTask");
  // Not ROS 2's form: as it is.
  EXPECT_EQ(graph::ros_type("ShapeType"), "ShapeType");
  EXPECT_EQ(graph::ros_type("a::dds_::"), "a::dds_::");
  EXPECT_EQ(graph::ros_service_type("Foo_Request_"), "Foo_Request_");
}

TEST(GraphNames, NodeNamesSplitIntoNameAndNamespace) {
  EXPECT_EQ(graph::split_node_name("/duo/left/bridge").name, "bridge");
  EXPECT_EQ(graph::split_node_name("/duo/left/bridge").ns, "/duo/left");
  EXPECT_EQ(graph::split_node_name("/talker").ns, "/");
  EXPECT_EQ(graph::split_node_name("/talker").name, "talker");
}

GraphSnapshot sample_graph() {
  GraphSnapshot g;
  g.participants = {{"/duo/left/bridge", "p1"}, {"/duo/left/bridge_raw", "p2"},
                    {"/duo/_duo_graph", "p3"},  {"", "p4"},
                    {"/duo/lonely_raw", "p5"},  {"/duo/planner", "p6"}};
  g.endpoints = {
      endpoint("rt/duo/left/odom", "nav_msgs::msg::dds_::Odometry_", "/duo/left/bridge", true, 1),
      endpoint("rt/duo/left/odom", "nav_msgs::msg::dds_::Odometry_", "/duo/left/bridge_raw", false,
               2),
      endpoint("rt/duo/left/odom", "other::Odometry", "participant 01.02", true, 3),
      endpoint("rq/duo/planRequest", "duo_msgs::srv::dds_::PlanTask_Request_", "/duo/planner",
               false, 4),
      endpoint("rr/duo/planReply", "duo_msgs::srv::dds_::PlanTask_Response_", "/duo/planner", true,
               5),
      endpoint("rq/duo/planRequest", "duo_msgs::srv::dds_::PlanTask_Request_", "/duo/left/bridge",
               true, 6),
      endpoint("rr/duo/planReply", "duo_msgs::srv::dds_::PlanTask_Response_", "/duo/left/bridge",
               false, 7),
      endpoint("ShapesDemo", "ShapeType", "participant 01.02", true, 8),
  };
  return g;
}

TEST(GraphNodes, RawParticipantsFoldIntoTheirNodeAndHiddenOnesAreLeftOut) {
  const auto g = sample_graph();
  EXPECT_EQ(graph::node_list(g),
            (std::vector<std::string>{"/duo/left/bridge", "/duo/lonely_raw", "/duo/planner"}));
  EXPECT_EQ(graph::node_of("/duo/left/bridge_raw", g), "/duo/left/bridge");
  EXPECT_EQ(graph::node_of("participant 01.02", g), "");
}

TEST(GraphTopics, OnlyRosTopicsAreListedWithEveryType) {
  const auto g = sample_graph();
  EXPECT_EQ(graph::format_topic_list(g, false), "/duo/left/odom\n");
  EXPECT_EQ(graph::format_topic_list(g, true),
            "/duo/left/odom [nav_msgs/msg/Odometry, other::Odometry]\n");
}

TEST(GraphTopics, InfoCountsAndVerboseEndpoints) {
  const auto g = sample_graph();
  EXPECT_EQ(graph::format_topic_info(g, "/nobody", false), std::nullopt);
  EXPECT_EQ(*graph::format_topic_info(g, "/duo/left/odom", false),
            "Type: nav_msgs/msg/Odometry, other::Odometry\nPublisher count: 2\n"
            "Subscription count: 1\n");
  const std::string v = *graph::format_topic_info(g, "/duo/left/odom", true);
  EXPECT_THAT(v, HasSubstr("Node name: bridge\nNode namespace: /duo/left\n"
                           "Topic type: nav_msgs/msg/Odometry\nEndpoint type: PUBLISHER\n"
                           "GID: 01.00.00.00.00.00.00.00.00.00.00.00.00.00.00.01\n"
                           "QoS profile:\n  Reliability: BEST_EFFORT\n"
                           "  History (Depth): UNKNOWN\n  Durability: VOLATILE\n"
                           "  Lifespan: Infinite\n  Deadline: Infinite\n"
                           "  Liveliness: AUTOMATIC\n  Liveliness lease duration: Infinite\n"));
  EXPECT_THAT(v, HasSubstr("Node name: _NODE_NAME_UNKNOWN_\n"
                           "Node namespace: _NODE_NAMESPACE_UNKNOWN_\n"));
  EXPECT_THAT(v, HasSubstr("\nPublisher count: 2\n"));
  EXPECT_THAT(v, HasSubstr("\nSubscription count: 1\n\nNode name: bridge\n"));
  EXPECT_THAT(v, Not(HasSubstr("warning")));  // best effort to best effort, volatile: fine
}

TEST(GraphQos, EachRequestedOverOfferedRuleIsNamed) {
  GraphEndpoint w = endpoint("rt/t", "T", "/w", true, 1);
  GraphEndpoint r = endpoint("rt/t", "T", "/r", false, 2);
  EXPECT_TRUE(graph::incompatibilities(w, r).empty());
  r.reliable = true;
  r.transient_local = true;
  r.deadline = 100ms;
  r.liveliness = GraphEndpoint::Liveliness::kManualByTopic;
  r.liveliness_lease = 1s;
  const auto why = graph::incompatibilities(w, r);
  ASSERT_EQ(why.size(), 5u);
  EXPECT_THAT(why[0], HasSubstr("reliability: the subscription asks RELIABLE"));
  EXPECT_THAT(why[1], HasSubstr("durability: the subscription asks TRANSIENT_LOCAL"));
  EXPECT_EQ(why[2],
            "deadline: the subscription asks 100000000 nanoseconds, the publisher offers Infinite");
  EXPECT_THAT(why[3], HasSubstr("asks MANUAL_BY_TOPIC, the publisher offers AUTOMATIC"));
  EXPECT_THAT(why[4], HasSubstr("liveliness lease duration"));
  // The writer offering as much or more: compatible.
  w.reliable = w.transient_local = true;
  w.deadline = 100ms;
  w.liveliness = GraphEndpoint::Liveliness::kManualByTopic;
  w.liveliness_lease = 500ms;
  EXPECT_TRUE(graph::incompatibilities(w, r).empty());
  // A shorter reader deadline, a weaker writer liveliness: incompatible again.
  r.deadline = 50ms;
  w.liveliness = GraphEndpoint::Liveliness::kManualByParticipant;
  EXPECT_EQ(graph::incompatibilities(w, r).size(), 2u);
}

TEST(GraphQos, TopicInfoWarnsOfAnIncompatiblePairNamingBoth) {
  GraphSnapshot g;
  g.participants = {{"/a/talker", "p1"}, {"/a/listener", "p2"}};
  g.endpoints = {endpoint("rt/t", "std_msgs::msg::dds_::String_", "/a/talker", true, 1),
                 endpoint("rt/t", "std_msgs::msg::dds_::String_", "/a/listener", false, 2)};
  g.endpoints[1].reliable = true;
  EXPECT_THAT(*graph::format_topic_info(g, "/t", false),
              HasSubstr("warning: incompatible QoS between subscription /a/listener (GID "
                        "01.00.00.00.00.00.00.00.00.00.00.00.00.00.00.02) and publisher "
                        "/a/talker (GID 01.00.00.00.00.00.00.00.00.00.00.00.00.00.00.01): "
                        "reliability: the subscription asks RELIABLE, the publisher offers "
                        "BEST_EFFORT\n"));
}

TEST(GraphNodes, InfoHasRos2SectionsWithServices) {
  const auto g = sample_graph();
  EXPECT_EQ(graph::format_node_info(g, "/duo/nobody"), std::nullopt);
  EXPECT_EQ(*graph::format_node_info(g, "/duo/planner"),
            "/duo/planner\n  Subscribers:\n  Publishers:\n  Service Servers:\n"
            "    /duo/plan: duo_msgs/srv/PlanTask\n  Service Clients:\n");
  EXPECT_EQ(*graph::format_node_info(g, "/duo/left/bridge"),
            "/duo/left/bridge\n  Subscribers:\n    /duo/left/odom: nav_msgs/msg/Odometry\n"
            "  Publishers:\n    /duo/left/odom: nav_msgs/msg/Odometry\n  Service Servers:\n"
            "  Service Clients:\n    /duo/plan: duo_msgs/srv/PlanTask\n");
}

}  // namespace
