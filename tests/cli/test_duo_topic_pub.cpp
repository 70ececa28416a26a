// `duo topic pub` as a real process on a test domain: typed readers of this process get the
// values it was given and the defaults elsewhere, --times N messages, `now` stamps and counting
// `seq`s; a duo-bridge on an emulated bus takes its WheelTorque as a command and drives the
// wheels; bad input is refused with one line, exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>

#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/hardware_bridge/control_table.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using duo::services::QosProfile;
using duo::test::Process;
using duo::test::wait_until;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
using namespace std::chrono_literals;
namespace hb = duo::hardware_bridge;
using Torque = duo_msgs::msg::WheelTorque;

//! Every message a typed subscription received, with the wall time it arrived.
template <typename T>
struct Inbox {
  std::mutex mutex;
  std::vector<T> messages;
  std::vector<std::chrono::system_clock::time_point> arrived;
  typename duo::services::Subscription<T>::Callback callback() {
    return [this](const T& m) {
      std::lock_guard lock(mutex);
      messages.push_back(m);
      arrived.push_back(duo::services::wall_clock_now());
    };
  }
  std::size_t size() {
    std::lock_guard lock(mutex);
    return messages.size();
  }
};

class DuoTopicPubTest : public ::testing::Test {
 protected:
  void SetUp() override {
    node = std::make_unique<duo::services::Node>("pub_test", "/", lease.id());
  }
  std::vector<std::string> duo_pub(std::vector<std::string> args) const {
    std::vector<std::string> argv{duo::test::bin("duo"), "topic", "pub"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--domain", std::to_string(lease.id())});
    return argv;
  }

  duo::test::DomainLease lease;
  std::unique_ptr<duo::services::Node> node;
};

TEST_F(DuoTopicPubTest, APoseStampedArrivesWithTheGivenValuesAndDefaultsElsewhere) {
  Inbox<geometry_msgs::msg::PoseStamped> got;
  auto sub = node->create_subscription<geometry_msgs::msg::PoseStamped>(
      "/pub_test/pose", QosProfile::reliable(10), got.callback());
  const auto r = duo::test::run(
      duo_pub({"/pub_test/pose", "geometry_msgs/msg/PoseStamped",
               "{header: {frame_id: map}, pose: {position: {x: 1.5, y: -2}, orientation: {w: 1}}}",
               "--once"}),
      30s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("publishing #1: {header: {stamp: {sec: 0, nanosec: 0}, frame_id: "
                               "'map'}, pose: {position: {x: 1.5, y: -2, z: 0}, orientation: "
                               "{x: 0, y: 0, z: 0, w: 1}}}\n"));
  ASSERT_TRUE(wait_until([&] { return got.size() >= 1; }, 10s));
  std::lock_guard lock(got.mutex);
  ASSERT_EQ(got.messages.size(), 1u);
  geometry_msgs::msg::PoseStamped expected;
  expected.header().frame_id("map");
  expected.pose().position().x(1.5);
  expected.pose().position().y(-2);
  expected.pose().orientation().w(1);
  EXPECT_EQ(got.messages[0], expected);
}

TEST_F(DuoTopicPubTest, TimesGivesThatManyMessagesStampedNowWithSeqCountingFromOne) {
  Inbox<Torque> got;
  auto sub = node->create_subscription<Torque>("/pub_test/torque", QosProfile::reliable(10),
                                               got.callback());
  const auto before = duo::services::wall_clock_now();
  const auto r = duo::test::run(
      duo_pub({"/pub_test/torque", "duo_msgs/WheelTorque", "{stamp: now, left: 0.5, right: -0.5}",
               "--times", "5", "--rate", "20"}),
      30s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("publishing #5: "));
  EXPECT_THAT(r.out, Not(HasSubstr("publishing #6")));
  ASSERT_TRUE(wait_until([&] { return got.size() >= 5; }, 10s)) << got.size();
  std::lock_guard lock(got.mutex);
  ASSERT_EQ(got.messages.size(), 5u);  // the publisher has exited: no more can come
  for (std::size_t i = 0; i < got.messages.size(); ++i) {
    SCOPED_TRACE(i);
    const Torque& m = got.messages[i];
    EXPECT_EQ(m.seq(), i + 1);
    EXPECT_EQ(m.left(), 0.5);
    EXPECT_EQ(m.right(), -0.5);
    // `now`: stamped when sent, after this test started it and before it arrived.
    const auto stamp = duo::services::from_stamp(m.stamp());
    EXPECT_GE(stamp, before);
    EXPECT_LE(stamp, got.arrived[i]);
    if (i > 0) {
      EXPECT_GT(stamp, duo::services::from_stamp(got.messages[i - 1].stamp()));
    }
    EXPECT_EQ(m.pose_stamp(), builtin_interfaces::msg::Time{});  // not given: its default
  }
}

TEST_F(DuoTopicPubTest, PublishesUntilInterruptedThenExits0) {
  Inbox<Torque> got;
  auto sub =
      node->create_subscription<Torque>("/pub_test/torque", QosProfile::sensor(10), got.callback());
  Process pub(duo_pub({"/pub_test/torque", "duo_msgs::msg::dds_::WheelTorque_", "{left: 1}",
                       "--rate", "50", "--qos", "sensor"}));
  ASSERT_TRUE(wait_until([&] { return got.size() >= 3; }, 20s)) << pub.err();
  pub.signal(SIGINT);
  EXPECT_EQ(pub.wait(10s), 0) << pub.err();
  EXPECT_THAT(pub.out(), StartsWith("publisher: beginning loop\npublishing #1: "));
}

TEST_F(DuoTopicPubTest, LatchedReachesASubscriberThatJoinsAfterTheMessage) {
  // One message in 100 s: the late reader can only have it from the writer's history.
  Process pub(duo_pub({"/pub_test/latched", "duo_msgs/msg/Stop",
                       "{engage: true, who: pub_test, why: latched}", "--rate", "0.01", "--qos",
                       "latched"}));
  ASSERT_TRUE(wait_until([&] { return pub.out().find("publishing #1") != std::string::npos; }, 20s))
      << pub.err();
  Inbox<duo_msgs::msg::Stop> got;
  auto sub = node->create_subscription<duo_msgs::msg::Stop>("/pub_test/latched",
                                                            QosProfile::latched(1), got.callback());
  ASSERT_TRUE(wait_until([&] { return got.size() >= 1; }, 20s));
  std::lock_guard lock(got.mutex);
  EXPECT_TRUE(got.messages[0].engage());
  EXPECT_EQ(got.messages[0].who(), "pub_test");
  pub.signal(SIGINT);
  EXPECT_EQ(pub.wait(10s), 0) << pub.err();
}

TEST_F(DuoTopicPubTest, ABridgeTakesItsWheelTorqueAndDrivesTheWheels) {
  hb::EmulatedBusOptions options;
  options.link = std::filesystem::temp_directory_path() /
                 ("duo-pub-test-" + std::to_string(::getpid()) + "-left");
  hb::EmulatedBus bus(options);
  auto status = node->create_subscription<duo_msgs::msg::BridgeStatus>("/duo/left/bridge_status",
                                                                       QosProfile::reliable());
  Process bridge({duo::test::bin("duo-bridge"), "--robot", "left", "--port", bus.port(), "--domain",
                  std::to_string(lease.id())});
  ASSERT_TRUE(wait_until(
      [&] {
        const auto s = status->latest();
        return s && s->state() == "running";
      },
      20s))
      << bridge.err();
  const auto goal_current = [&](std::uint8_t id) {
    return bus.servo(id).table_value(hb::xm430::kGoalCurrent, 2);
  };
  ASSERT_EQ(goal_current(1), 0);
  // 100 Hz, well inside the bridge's 50 ms command timeout: a steady command.
  Process pub(duo_pub({"/duo/left/wheel_torque", "duo_msgs/msg/WheelTorque",
                       "{stamp: now, left: 0.3, right: 0.3}", "--rate", "100"}));
  ASSERT_TRUE(wait_until([&] { return goal_current(1) != 0 && goal_current(2) != 0; }, 20s))
      << pub.err() << bridge.err();
  pub.signal(SIGINT);
  EXPECT_EQ(pub.wait(10s), 0) << pub.err();
  // Its commands were what drove them: without them the bridge's timeout zeroes the wheels.
  EXPECT_TRUE(wait_until([&] { return goal_current(1) == 0 && goal_current(2) == 0; }, 10s));
  EXPECT_THAT(bridge.err(), HasSubstr("no wheel_torque for 50 ms: commanding zero current"));
}

TEST_F(DuoTopicPubTest, BadInputIsRefusedWithOneLineAndExit2) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"/t", "geometry_msgs/Pose", "{position: {x: 1"}, "error: bad YAML: "},
      {{"/t", "geometry_msgs/Pose", "{foo: 1}"},
       "error: no field 'foo' in geometry_msgs/msg/Pose (fields: position, orientation)"},
      {{"/t", "geometry_msgs/PoseStamped", "pose: {position: {x: abc}}"},
       "error: pose.position.x: expected a float64, got 'abc'"},
      {{"/t", "duo_msgs/WheelTorque", "seq: -1"},
       "error: seq: expected a uint32 in [0, 4294967295], got '-1'"},
      {{"/t", "duo_msgs/Nothing"}, "error: unknown message type 'duo_msgs/Nothing'"},
      {{"bad topic", "duo_msgs/WheelTorque"}, "error: "},
      {{"/t", "duo_msgs/WheelTorque", "--qos", "fast"}, "error: "},
  };
  for (const auto& [args, line] : cases) {
    SCOPED_TRACE(::testing::PrintToString(args));
    const auto r = duo::test::run(duo_pub(args), 30s);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const std::string err = duo::test::without_security_off(r.err);
    EXPECT_THAT(err, StartsWith(line));
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

}  // namespace
