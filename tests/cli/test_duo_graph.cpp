// `duo topic list|info` and `duo node list|info` as real processes against nodes of this test
// process, each test on its own domain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"

namespace {

using duo::services::Node;
using duo::services::QosProfile;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;
using Request = duo_msgs::srv::PlanTask_Request;
using Response = duo_msgs::srv::PlanTask_Response;

class DuoGraphTest : public ::testing::Test {
 protected:
  void SetUp() override {
    talker = std::make_unique<Node>("talker", "/graph_test", lease.id());
    listener = std::make_unique<Node>("listener", "/graph_test", lease.id());
    caller = std::make_unique<Node>("caller", "/graph_test", lease.id());
    // odom: a best-effort writer and a reliable reader, which cannot match.
    odom_pub = talker->create_publisher<nav_msgs::msg::Odometry>("odom", QosProfile::sensor());
    odom_sub =
        listener->create_subscription<nav_msgs::msg::Odometry>("odom", QosProfile::reliable());
    // torque: reliable both, the reader's deadline longer than the writer's: they match.
    torque_pub = talker->create_publisher<duo_msgs::msg::WheelTorque>(
        "torque", QosProfile::reliable().with_deadline(100ms));
    torque_sub = listener->create_subscription<duo_msgs::msg::WheelTorque>(
        "torque", QosProfile::reliable().with_deadline(200ms));
    // A raw reader too: it lives on the participant /graph_test/listener_raw.
    torque_raw =
        listener->create_raw_subscription("/graph_test/torque", "duo_msgs::msg::dds_::WheelTorque_",
                                          QosProfile::reliable(), [](const auto&) {});
    server = talker->create_service<Request, Response>(
        "plan", [](const duo::services::RequestHandle&, const Request&) {});
    client = caller->create_client<Request, Response>("/graph_test/plan");
  }

  duo::test::RunResult duo_cmd(std::vector<std::string> args) {
    std::vector<std::string> argv{duo::test::bin("duo")};
    argv.insert(argv.end(), args.begin(), args.end());
    // A longer window than the default 2 s: the machine may be loaded.
    argv.insert(argv.end(), {"--wait", "3", "--domain", std::to_string(lease.id())});
    return duo::test::run(argv, 30s);
  }

  duo::test::DomainLease lease;
  std::unique_ptr<Node> talker, listener, caller;
  std::shared_ptr<duo::services::Publisher<nav_msgs::msg::Odometry>> odom_pub;
  std::shared_ptr<duo::services::Subscription<nav_msgs::msg::Odometry>> odom_sub;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::WheelTorque>> torque_pub;
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::WheelTorque>> torque_sub;
  std::shared_ptr<duo::services::RawSubscription> torque_raw;
  std::shared_ptr<duo::services::ServiceServer<Request, Response>> server;
  std::shared_ptr<duo::services::ServiceClient<Request, Response>> client;
};

TEST_F(DuoGraphTest, TopicListShowsTheRosTopicsSortedWithRos2Types) {
  const auto plain = duo_cmd({"topic", "list"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out, "/graph_test/odom\n/graph_test/torque\n");  // no rq/ rr/ topics
  const auto typed = duo_cmd({"topic", "list", "-t"});
  ASSERT_EQ(typed.exit_code, 0) << typed.err;
  EXPECT_EQ(typed.out,
            "/graph_test/odom [nav_msgs/msg/Odometry]\n"
            "/graph_test/torque [duo_msgs/msg/WheelTorque]\n");
}

TEST_F(DuoGraphTest, TopicInfoCountsAndWarnsOnlyOfTheIncompatiblePair) {
  const auto odom = duo_cmd({"topic", "info", "/graph_test/odom"});
  ASSERT_EQ(odom.exit_code, 0) << odom.err;
  EXPECT_THAT(odom.out, HasSubstr("Type: nav_msgs/msg/Odometry\nPublisher count: 1\n"
                                  "Subscription count: 1\n"));
  EXPECT_THAT(odom.out, HasSubstr("warning: incompatible QoS between subscription "
                                  "/graph_test/listener (GID "));
  EXPECT_THAT(odom.out, HasSubstr(") and publisher /graph_test/talker (GID "));
  EXPECT_THAT(odom.out, HasSubstr("reliability: the subscription asks RELIABLE, the publisher "
                                  "offers BEST_EFFORT\n"));

  const auto torque = duo_cmd({"topic", "info", "/graph_test/torque", "-v"});
  ASSERT_EQ(torque.exit_code, 0) << torque.err;
  EXPECT_THAT(torque.out, HasSubstr("Type: duo_msgs/msg/WheelTorque\n\nPublisher count: 1\n\n"
                                    "Node name: talker\nNode namespace: /graph_test\n"
                                    "Topic type: duo_msgs/msg/WheelTorque\n"
                                    "Endpoint type: PUBLISHER\nGID: "));
  EXPECT_THAT(torque.out, HasSubstr("  Reliability: RELIABLE\n  History (Depth): UNKNOWN\n"
                                    "  Durability: VOLATILE\n  Lifespan: Infinite\n"
                                    "  Deadline: 100000000 nanoseconds\n"));
  // The typed and the raw reader, both the listener's.
  EXPECT_THAT(torque.out, HasSubstr("Subscription count: 2\n\nNode name: listener\n"));
  EXPECT_THAT(torque.out, HasSubstr("  Deadline: 200000000 nanoseconds\n"));
  EXPECT_THAT(torque.out, Not(HasSubstr("listener_raw")));
  EXPECT_THAT(torque.out, Not(HasSubstr("warning")));
}

TEST_F(DuoGraphTest, NodeListNamesEachNodeOnceWithoutRawOrHiddenParticipants) {
  const auto r = duo_cmd({"node", "list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "/graph_test/caller\n/graph_test/listener\n/graph_test/talker\n");
}

TEST_F(DuoGraphTest, NodeInfoHasRos2SectionsWithServices) {
  const auto talker_info = duo_cmd({"node", "info", "/graph_test/talker"});
  ASSERT_EQ(talker_info.exit_code, 0) << talker_info.err;
  EXPECT_EQ(talker_info.out,
            "/graph_test/talker\n  Subscribers:\n  Publishers:\n"
            "    /graph_test/odom: nav_msgs/msg/Odometry\n"
            "    /graph_test/torque: duo_msgs/msg/WheelTorque\n"
            "  Service Servers:\n    /graph_test/plan: duo_msgs/srv/PlanTask\n"
            "  Service Clients:\n");
  const auto caller_info = duo_cmd({"node", "info", "/graph_test/caller"});
  ASSERT_EQ(caller_info.exit_code, 0) << caller_info.err;
  EXPECT_EQ(caller_info.out,
            "/graph_test/caller\n  Subscribers:\n  Publishers:\n  Service Servers:\n"
            "  Service Clients:\n    /graph_test/plan: duo_msgs/srv/PlanTask\n");
}

TEST_F(DuoGraphTest, WhatNobodyHasIsOneErrorLineAndExit1) {
  const auto topic = duo_cmd({"topic", "info", "/graph_test/nothing"});
  EXPECT_EQ(topic.exit_code, 1);
  EXPECT_EQ(topic.out, "");
  EXPECT_EQ(duo::test::without_security_off(topic.err),
            "error: topic /graph_test/nothing: not seen on domain " + std::to_string(lease.id()) +
                " within 3 s\n");
  const auto node = duo_cmd({"node", "info", "/graph_test/nobody"});
  EXPECT_EQ(node.exit_code, 1);
  EXPECT_EQ(duo::test::without_security_off(node.err),
            "error: node /graph_test/nobody: not seen on domain " + std::to_string(lease.id()) +
                " within 3 s\n");
}

}  // namespace
