// duo-bridge as a real process, on its own DDS domain, driving the emulated servos on a pty
// that lives in this test process.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <utility>
#include <vector>

#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/hardware_bridge/bridge_config.hpp"  // reads --print-config back
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::hardware_bridge {
namespace {

namespace x = xm430;
using namespace std::chrono_literals;
using duo::services::QosProfile;
using duo::test::wait_until;
using ::testing::HasSubstr;

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("duo-bridge-proc-" + std::to_string(::getpid()) + "-" + name);
}

//! The emulator, a DDS node for the test, and duo-bridge for robot "left".
class DuoBridgeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    EmulatedBusOptions options;
    options.link = temp_path("port");
    emulator = std::make_unique<EmulatedBus>(options);
    node = std::make_unique<duo::services::Node>("bridge_test", "/duo/left", lease.id());
    torque_pub =
        node->create_publisher<duo_msgs::msg::WheelTorque>("wheel_torque", QosProfile::reliable());
    stop_pub = node->create_publisher<duo_msgs::msg::Stop>("/duo/stop", QosProfile::reliable(10));
    joints = node->create_subscription<sensor_msgs::msg::JointState>(
        "joint_states", QosProfile::sensor(),
        [this](const sensor_msgs::msg::JointState&) { ++joint_count; });
    odom = node->create_subscription<nav_msgs::msg::Odometry>("odom", QosProfile::sensor());
    status = node->create_subscription<duo_msgs::msg::BridgeStatus>("bridge_status",
                                                                    QosProfile::reliable());
  }

  void start(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {
        duo::test::bin("duo-bridge"), "--robot", "left", "--port", emulator->port(), "--domain",
        std::to_string(lease.id())};
    argv.insert(argv.end(), extra.begin(), extra.end());
    bridge = std::make_unique<duo::test::Process>(argv);
  }

  std::optional<duo_msgs::msg::BridgeStatus> last_status() const { return status->latest(); }
  bool status_is(const std::string& state) const {
    const auto s = last_status();
    return s && s->state() == state;
  }
  void command(double left, double right) {
    duo_msgs::msg::WheelTorque m;
    m.stamp() = duo::services::now_stamp();
    m.left(left);
    m.right(right);
    m.seq(seq++);
    torque_pub->publish(m);
  }
  void send_stop(bool engage) {
    duo_msgs::msg::Stop m;
    m.stamp() = duo::services::now_stamp();
    m.who("test");
    m.why(engage ? "testing the stop" : "test over");
    m.engage(engage);
    stop_pub->publish(m);
  }

  duo::test::DomainLease lease;
  std::unique_ptr<EmulatedBus> emulator;
  std::unique_ptr<duo::services::Node> node;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::WheelTorque>> torque_pub;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::Stop>> stop_pub;
  std::shared_ptr<duo::services::Subscription<sensor_msgs::msg::JointState>> joints;
  std::shared_ptr<duo::services::Subscription<nav_msgs::msg::Odometry>> odom;
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::BridgeStatus>> status;
  std::atomic<std::uint64_t> joint_count{0};
  std::uint32_t seq{0};
  std::unique_ptr<duo::test::Process> bridge;
};

TEST_F(DuoBridgeTest, PublishesJointStatesOdometryAndStatus) {
  emulator->servo(2).set_temperature(37);
  start();
  ASSERT_TRUE(wait_until([&] { return status_is("running") && joint_count > 20; }, 15s))
      << bridge->err();
  const auto j = joints->latest();
  ASSERT_TRUE(j);
  EXPECT_THAT(j->name(), ::testing::ElementsAre("left_wheel", "right_wheel"));
  EXPECT_EQ(j->position().size(), 2u);
  EXPECT_EQ(j->velocity().size(), 2u);
  EXPECT_EQ(j->effort().size(), 2u);
  ASSERT_TRUE(wait_until([&] { return odom->latest().has_value(); }, 5s));
  EXPECT_EQ(odom->latest()->header().frame_id(), "left/odom");
  ASSERT_TRUE(wait_until(
      [&] {
        auto s = last_status();
        return s && s->servos().size() == 2 && s->servos()[1].temperature_c() == 37;
      },
      5s));
  const auto s = *last_status();
  EXPECT_EQ(s.robot(), "left");
  EXPECT_EQ(s.port(), emulator->port());
  EXPECT_TRUE(s.fast_sync_read());
  EXPECT_EQ(s.bytes_per_cycle(), 72u);
  EXPECT_NEAR(s.servos()[0].voltage_v(), 12.0, 1e-9);
  EXPECT_GT(s.cycle().cycles(), 0u);
  EXPECT_GT(s.cycle().rate_hz(), 0.0);
}

TEST_F(DuoBridgeTest, TorqueReachesTheWheelsAndAStopZeroesThemUntilCleared) {
  start();
  ASSERT_TRUE(wait_until([&] { return status_is("running"); }, 15s)) << bridge->err();
  const double quantum = x::kCurrentUnitA * x::kTorqueConstantNmPerA;
  auto torque_is = [&](double left, double right) {
    command(0.6, -0.4);
    const auto now = emulator->clock().now();
    // The right wheel is mirrored: its shaft torque has the opposite sign.
    return std::abs(emulator->servo(1).output_torque(now) - left) <= quantum &&
           std::abs(emulator->servo(2).output_torque(now) - right) <= quantum;
  };
  ASSERT_TRUE(wait_until([&] { return torque_is(0.6, 0.4); }, 5s));
  send_stop(true);
  ASSERT_TRUE(wait_until([&] { return torque_is(0.0, 0.0) && status_is("stopped"); }, 5s));
  EXPECT_TRUE(last_status()->stop_engaged());
  send_stop(false);
  ASSERT_TRUE(wait_until([&] { return torque_is(0.6, 0.4) && status_is("running"); }, 5s));
  // Silence: the command timeout zeroes the wheels and is counted.
  ASSERT_TRUE(wait_until(
      [&] {
        const auto s = last_status();
        return s && s->watchdog_trips() >= 1 &&
               emulator->servo(1).table_value(x::kGoalCurrent, 2) == 0;
      },
      5s));
}

TEST_F(DuoBridgeTest, AnAlertIsLoggedAndPublished) {
  const auto config = temp_path("no-reboot.yaml");
  {
    std::ofstream out(config);
    out << "bridge:\n  reboot_on_hardware_error: false\n";
  }
  start({"--config", config.string()});
  ASSERT_TRUE(wait_until([&] { return status_is("running"); }, 15s)) << bridge->err();
  emulator->servo(1).inject_hardware_error(x::kOverloadError);
  ASSERT_TRUE(wait_until(
      [&] {
        const auto s = last_status();
        return s && s->state() == "fault" && s->servos().size() == 2 &&
               s->servos()[0].hardware_error() == x::kOverloadError && s->servos()[0].alert();
      },
      5s));
  EXPECT_THAT(last_status()->reason(), HasSubstr("overload"));
  EXPECT_TRUE(wait_until(
      [&] { return bridge->err().find("hardware error: overload") != std::string::npos; }, 2s))
      << bridge->err();
  std::filesystem::remove(config);
}

TEST_F(DuoBridgeTest, RecoversFromAnUnpluggedPort) {
  start();
  ASSERT_TRUE(wait_until([&] { return status_is("running"); }, 15s)) << bridge->err();
  emulator->unplug();
  ASSERT_TRUE(wait_until([&] { return status_is("disconnected"); }, 5s));
  EXPECT_TRUE(bridge->running());
  emulator->plug();
  ASSERT_TRUE(wait_until(
      [&] {
        const auto s = last_status();
        return s && s->state() == "running" && s->reconnects() == 1;
      },
      10s))
      << bridge->err();
  EXPECT_EQ(emulator->servo(1).table_value(x::kTorqueEnable, 1), 1);
}

TEST_F(DuoBridgeTest, AWrongBaudIsAClearErrorAndTheBridgeKeepsTrying) {
  start({"--baud", "57600"});
  ASSERT_TRUE(wait_until(
      [&] { return bridge->err().find("no reply from servo ID 1") != std::string::npos; }, 15s))
      << bridge->err();
  EXPECT_THAT(bridge->err(), HasSubstr("57600 baud"));
  EXPECT_THAT(bridge->err(), HasSubstr(emulator->port()));
  ASSERT_TRUE(wait_until([&] { return status_is("fault"); }, 5s));
  EXPECT_TRUE(bridge->running());
}

TEST_F(DuoBridgeTest, SigtermReleasesTheWheelsAndExitsZero) {
  start();
  ASSERT_TRUE(wait_until([&] { return status_is("running"); }, 15s)) << bridge->err();
  bridge->signal(SIGTERM);
  const auto code = bridge->wait(10s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0) << bridge->err();
  EXPECT_TRUE(
      wait_until([&] { return emulator->servo(1).table_value(x::kTorqueEnable, 1) == 0; }, 2s));
}

//! Writes `text` to a file named after this process and `name`; removed by the caller.
std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(DuoBridgeUsage, BadArgumentsAndConfigsExitWithCode2) {
  auto r = duo::test::run({duo::test::bin("duo-bridge"), "--robot", "middle"}, 10s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = duo::test::run({duo::test::bin("duo-bridge"), "--robot", "left", "--baud", "1234"}, 10s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "error: command line: bridge.baud: must be a standard rate between 9600 and "
            "4000000, got 1234\n");
}

// Issue 13: a given --baud 0 or --port '' is checked like the config's value, never read as
// "not given" (which ran the bridge at 1 Mbps on /dev/ttyUSB0).
TEST(DuoBridgeUsage, AZeroBaudAndAnEmptyPortAreRefusedNotDefaulted) {
  auto r = duo::test::run({duo::test::bin("duo-bridge"), "--robot", "left", "--baud", "0"}, 10s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "error: command line: bridge.baud: must be a standard rate between 9600 and "
            "4000000, got 0\n");
  r = duo::test::run({duo::test::bin("duo-bridge"), "--robot", "left", "--port", ""}, 10s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "error: command line: bridge.port: must not be empty\n");
  r = duo::test::run({duo::test::bin("duo-bridge"), "--robot", "left", "--baud", "1e308"}, 10s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST(DuoBridgeUsage, ConfigValuesPastTheirBoundsAreRefused) {
  for (const auto& [yaml, key] : std::vector<std::pair<std::string, std::string>>{
           {"bridge: {reconnect_backoff_max: 1.0e308}\n", "bridge.reconnect_backoff_max"},
           {"bridge: {health_period: 1.0e9}\n", "bridge.health_period"},
           {"bridge: {max_missed_cycles: 1000000000}\n", "bridge.max_missed_cycles"}}) {
    const auto config = write_file("bound.yaml", yaml);
    const auto r = duo::test::run(
        {duo::test::bin("duo-bridge"), "--robot", "left", "--config", config.string()}, 10s);
    EXPECT_EQ(r.exit_code, 2) << yaml << r.err;
    EXPECT_EQ(r.err.rfind("error: " + config.string() + ": " + key + ": must be in ", 0), 0u)
        << r.err;
    std::filesystem::remove(config);
  }
}

TEST(DuoBridgeUsage, ABadConfigIsOneLinePrefixedOnce) {
  const auto config = write_file("typo.yaml", "bridge:\n  comand_timeout: 0.05\n");
  const auto r = duo::test::run(
      {duo::test::bin("duo-bridge"), "--robot", "left", "--config", config.string()}, 10s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + config.string() +
                       ": bridge.comand_timeout: unknown key (did you mean 'command_timeout'?)\n");
  std::filesystem::remove(config);
}

TEST(DuoBridgeUsage, ARobotTheDriverCannotServeIsRefusedByItsFile) {
  const auto robot = write_file("robot.yaml", "robot:\n  max_current: 5\n");
  const auto r = duo::test::run(
      {duo::test::bin("duo-bridge"), "--robot", "left", "--robot-description", robot.string()},
      10s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "error: " + robot.string() + ": robot.max_current: must be in (0, 3.20917] A, got 5\n");
  std::filesystem::remove(robot);
}

TEST(DuoBridgeUsage, PrintConfigShowsTheEffectiveConfigAndRobotAndReadsBack) {
  const auto config = write_file("print.yaml", "bridge:\n  odom_rate: 50\n");
  const auto robot = write_file("print-robot.yaml", "robot:\n  wheel_radius: 0.05\n");
  const auto r = duo::test::run(
      {duo::test::bin("duo-bridge"), "--robot", "right", "--config", config.string(),
       "--robot-description", robot.string(), "--port", "/dev/ttyUSB7", "--print-config"},
      10s);
  std::filesystem::remove(config);
  std::filesystem::remove(robot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("# --robot right: topics under /duo/right\n"));
  // The bridge's part reads back as a --config file, the robot's as a --robot-description.
  const auto split = r.out.find("\nrobot:\n");
  ASSERT_NE(split, std::string::npos) << r.out;
  const auto bridge =
      duo::config::read_text<BridgeConfig>(r.out.substr(0, split), "printed", "bridge");
  EXPECT_EQ(bridge.port, "/dev/ttyUSB7");
  EXPECT_EQ(bridge.odom_rate, 50);
  EXPECT_EQ(bridge.cycle_rate, BridgeConfig{}.cycle_rate);
  const auto description =
      duo::config::read_text<RobotDescription>(r.out.substr(split + 1), "printed", "robot");
  EXPECT_EQ(description.wheel_radius, 0.05);
  EXPECT_EQ(description.right.servo_id, 2);
}

}  // namespace
}  // namespace duo::hardware_bridge
