// ROS 2's discovery both ways with a ROS 2 participant played by Cyclone DDS (cyclone_ros2.c,
// ROS 2 Humble's types and QoS): it reads the ros_discovery_info our nodes publish, and `duo
// node` shows the node it announces. Both sides keep to loopback (Cyclone by CYCLONEDDS_URI, ours
// by loopback.xml), on the test's domain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <memory>
#include <regex>

#include "cyclone_peer.hpp"
#include "duo/common/dds_profile.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using duo::services::Node;
using duo::services::QosProfile;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

#define SKIP_WITHOUT_CYCLONE()                                                         \
  if (!duo::test::kHaveCyclone) {                                                      \
    GTEST_SKIP() << "Cyclone DDS is not installed (cyclonedds-dev, cyclonedds-tools: " \
                    "scripts/install-deps)";                                           \
  }

class Ros2InteropTest : public ::testing::Test {
 protected:
  // This process's nodes too: the profile reaches the participant factory before the first one.
  void SetUp() override {
    duo::app::set_dds_profile(duo::app::DdsProfile{duo::test::kLoopbackProfile, "the test"});
  }

  std::unique_ptr<duo::test::Process> cyclone(const std::string& mode) {
    return duo::test::start_cyclone(mode, lease.id());
  }

  duo::test::RunResult duo_cmd(std::vector<std::string> args) {
    std::vector<std::string> argv{duo::test::bin("duo")};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--wait", "3", "--domain", std::to_string(lease.id())});
    return duo::test::run(argv, 30s, {{"DUO_DDS_PROFILE", duo::test::kLoopbackProfile}});
  }

  duo::test::DomainLease lease;
};

// The GID `duo topic info -v` prints for the one endpoint of `kind` (PUBLISHER, SUBSCRIPTION).
std::string gid_in_topic_info(const std::string& info, const std::string& kind) {
  std::smatch m;
  const std::regex re("Endpoint type: " + kind + "\nGID: ([0-9a-f.]+)\n");
  return std::regex_search(info, m, re) ? m[1].str() : std::string();
}

TEST_F(Ros2InteropTest, CycloneReadsOurNodeWithTheGidsOfItsEndpoints) {
  SKIP_WITHOUT_CYCLONE();
  auto reader = cyclone("listen");
  Node node("talker", "/interop", lease.id());
  auto pub = node.create_publisher<std_msgs::msg::Header>("chatter", QosProfile::reliable());
  auto sub =
      node.create_subscription<std_msgs::msg::Header>("/interop/cmd", QosProfile::reliable());

  // What `duo topic info -v` (another participant's discovery) says the endpoints' GIDs are.
  const auto pub_info = duo_cmd({"topic", "info", "/interop/chatter", "-v"});
  ASSERT_EQ(pub_info.exit_code, 0) << pub_info.err;
  const auto sub_info = duo_cmd({"topic", "info", "/interop/cmd", "-v"});
  ASSERT_EQ(sub_info.exit_code, 0) << sub_info.err;
  const std::string writer = gid_in_topic_info(pub_info.out, "PUBLISHER");
  const std::string reader_gid = gid_in_topic_info(sub_info.out, "SUBSCRIPTION");
  ASSERT_EQ(writer.size(), 16u * 3 - 1) << pub_info.out;
  ASSERT_EQ(reader_gid.size(), 16u * 3 - 1) << sub_info.out;

  // Humble's 24-byte gid: the 16 bytes of the GUID, then zeros. The participant's message after
  // both endpoints: its node, named as ROS splits "/interop/talker", with both gids.
  const std::string zeros = ".00.00.00.00.00.00.00.00";
  const std::string expected = "  node namespace=/interop name=talker\n    reader " + reader_gid +
                               zeros + "\n    writer " + writer + zeros + "\nend\n";
  EXPECT_TRUE(
      duo::test::wait_until([&] { return reader->out().find(expected) != std::string::npos; }, 20s))
      << reader->out() << reader->err();
  // The participant's gid: the writer's GUID prefix, entity id 0.0.1.c1 (a participant's).
  EXPECT_THAT(reader->out(), HasSubstr("participant " + writer.substr(0, 12 * 3) + "00.00.01.c1" +
                                       zeros + "\n  node namespace=/interop name=talker\n"));

  // Destroying an endpoint republishes: the node without its reader.
  sub.reset();
  const std::string without_reader =
      "  node namespace=/interop name=talker\n    writer " + writer + zeros + "\nend\n";
  EXPECT_TRUE(duo::test::wait_until(
      [&] { return reader->out().find(without_reader) != std::string::npos; }, 20s))
      << reader->out();
}

TEST_F(Ros2InteropTest, DuoNodeShowsTheRos2NodeAndItsPublisher) {
  SKIP_WITHOUT_CYCLONE();
  auto talker = cyclone("talker");
  ASSERT_TRUE(
      duo::test::wait_until([&] { return talker->out().find("end\n") != std::string::npos; }, 20s))
      << talker->err();

  const auto list = duo_cmd({"node", "list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(list.out, "/ros_side/talker\n");

  const auto info = duo_cmd({"node", "info", "/ros_side/talker"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(info.out,
            "/ros_side/talker\n  Subscribers:\n  Publishers:\n    /chatter: std_msgs/msg/String\n"
            "  Service Servers:\n  Service Clients:\n");

  // The publisher is the node's by its gid, which is the one the talker announced.
  const auto topic = duo_cmd({"topic", "info", "/chatter", "-v"});
  ASSERT_EQ(topic.exit_code, 0) << topic.err;
  EXPECT_THAT(topic.out, HasSubstr("Node name: talker\nNode namespace: /ros_side\n"
                                   "Topic type: std_msgs/msg/String\nEndpoint type: PUBLISHER\n"));
  const std::string gid = gid_in_topic_info(topic.out, "PUBLISHER");
  ASSERT_FALSE(gid.empty()) << topic.out;
  EXPECT_THAT(talker->out(), HasSubstr("    writer " + gid + ".00.00.00.00.00.00.00.00\n"));
}

TEST_F(Ros2InteropTest, CyclonePoseTopicIsListedWithItsRos2Type) {
  SKIP_WITHOUT_CYCLONE();
  auto pose = cyclone("pose");
  const auto list = duo_cmd({"topic", "list", "-t"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_THAT(list.out, HasSubstr("/cyclone/pose [geometry_msgs/msg/PoseStamped]\n"));
}

// A topic another DDS implementation publishes with ROS 2's names decodes by its type name, as
// ros2 topic echo prints it.
TEST_F(Ros2InteropTest, DuoTopicEchoPrintsTheCyclonePoseAsRos2Would) {
  SKIP_WITHOUT_CYCLONE();
  auto pose = cyclone("pose");
  const auto echo = duo_cmd({"topic", "echo", "/cyclone/pose", "--once"});
  ASSERT_EQ(echo.exit_code, 0) << echo.err;
  EXPECT_EQ(echo.out,
            "header:\n"
            "  stamp:\n"
            "    sec: 12\n"
            "    nanosec: 34\n"
            "  frame_id: cyclone\n"
            "pose:\n"
            "  position:\n"
            "    x: 1.0\n"
            "    y: 2.0\n"
            "    z: 3.0\n"
            "  orientation:\n"
            "    x: 0.0\n"
            "    y: 0.0\n"
            "    z: 0.0\n"
            "    w: 1.0\n"
            "---\n");
}

}  // namespace
