// `duo stop` against real processes over DDS, each test on its own domain: two duo-bridge on
// emulated servo buses in this process (and a duo-controller where a holder is needed), as the
// Pis would run them (docs/control.md, "The latched stop").

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/hardware_bridge/control_table.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using duo::services::QosProfile;
using duo::test::Process;
using duo::test::wait_until;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;
namespace hb = duo::hardware_bridge;

std::filesystem::path temp_link(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("duo-stop-test-" + std::to_string(::getpid()) + "-" + name);
}

class DuoStopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    node = std::make_unique<duo::services::Node>("stop_test", "/duo", lease.id());
    for (const std::string robot : {"left", "right"}) {
      hb::EmulatedBusOptions options;
      options.link = temp_link(robot);
      buses[robot] = std::make_unique<hb::EmulatedBus>(options);
      bridge_status[robot] = node->create_subscription<duo_msgs::msg::BridgeStatus>(
          "/duo/" + robot + "/bridge_status", QosProfile::reliable());
      controller_status[robot] = node->create_subscription<duo_msgs::msg::ControllerStatus>(
          "/duo/" + robot + "/controller_status", QosProfile::reliable());
    }
  }

  std::string domain() const { return std::to_string(lease.id()); }

  void start_bridge(const std::string& robot) {
    bridges[robot] = std::make_unique<Process>(
        std::vector<std::string>{duo::test::bin("duo-bridge"), "--robot", robot, "--port",
                                 buses[robot]->port(), "--domain", domain()});
  }
  void start_controller(const std::string& robot) {
    controllers[robot] = std::make_unique<Process>(std::vector<std::string>{
        duo::test::bin("duo-controller"), "--robot", robot, "--domain", domain()});
  }
  //! Stops a bridge process (SIGTERM, then waits) and forgets its last status.
  void end_bridge(const std::string& robot) {
    bridges[robot]->signal(SIGTERM);
    ASSERT_TRUE(bridges[robot]->wait(10s)) << bridges[robot]->err();
    bridges.erase(robot);
    bridge_status[robot] = node->create_subscription<duo_msgs::msg::BridgeStatus>(
        "/duo/" + robot + "/bridge_status", QosProfile::reliable());
  }

  std::optional<duo_msgs::msg::BridgeStatus> status_of(const std::string& robot) const {
    return bridge_status.at(robot)->latest();
  }
  bool bridge_is(const std::string& robot, const std::string& state, bool stop_engaged) const {
    const auto s = status_of(robot);
    return s && s->state() == state && s->stop_engaged() == stop_engaged;
  }
  bool bridges_running() const {
    return bridge_is("left", "running", false) && bridge_is("right", "running", false);
  }
  std::optional<duo_msgs::msg::ControllerStatus> controller_of(const std::string& robot) const {
    return controller_status.at(robot)->latest();
  }
  std::string err_of_all() const {
    std::string out;
    for (const auto& [robot, p] : bridges) out += "bridge-" + robot + ":\n" + p->err();
    for (const auto& [robot, p] : controllers) out += "controller-" + robot + ":\n" + p->err();
    return out;
  }

  duo::test::RunResult duo_stop(std::vector<std::string> args) const {
    std::vector<std::string> argv = {duo::test::bin("duo"), "stop", "--domain", domain()};
    argv.insert(argv.end(), args.begin(), args.end());
    return duo::test::run(argv, 20s);
  }

  duo::test::DomainLease lease;
  std::unique_ptr<duo::services::Node> node;
  std::map<std::string, std::unique_ptr<hb::EmulatedBus>> buses;
  std::map<std::string, std::shared_ptr<duo::services::Subscription<duo_msgs::msg::BridgeStatus>>>
      bridge_status;
  std::map<std::string,
           std::shared_ptr<duo::services::Subscription<duo_msgs::msg::ControllerStatus>>>
      controller_status;
  std::map<std::string, std::unique_ptr<Process>> bridges;
  std::map<std::string, std::unique_ptr<Process>> controllers;
};

TEST_F(DuoStopTest, StopsEveryBridgeAndReleasesThem) {
  start_bridge("left");
  start_bridge("right");
  ASSERT_TRUE(wait_until([&] { return bridges_running(); }, 20s)) << err_of_all();

  const auto stop = duo_stop({"--why", "check the net"});
  EXPECT_EQ(stop.exit_code, 0) << stop.err;
  EXPECT_THAT(stop.out, HasSubstr("stop engaged for every robot"));
  for (const std::string robot : {"left", "right"}) {
    ASSERT_TRUE(wait_until([&] { return bridge_is(robot, "stopped", true); }, 1s)) << robot;
    EXPECT_EQ(status_of(robot)->reason(), "stop from operator: check the net");
    EXPECT_EQ(buses[robot]->servo(1).table_value(hb::xm430::kGoalCurrent, 2), 0);
  }
  const auto release = duo_stop({"--release"});
  EXPECT_EQ(release.exit_code, 0) << release.err;
  EXPECT_THAT(release.out, HasSubstr("stop released for every robot"));
  EXPECT_TRUE(wait_until([&] { return bridges_running(); }, 1s)) << err_of_all();
  EXPECT_THAT(err_of_all(), HasSubstr("stop engaged by 'operator': check the net"));
  EXPECT_THAT(err_of_all(), HasSubstr("stop released by 'operator': duo stop --release from "));
}

TEST_F(DuoStopTest, ARobotsStopEngagesOnlyItsBridge) {
  start_bridge("left");
  start_bridge("right");
  ASSERT_TRUE(wait_until([&] { return bridges_running(); }, 20s)) << err_of_all();

  const auto stop = duo_stop({"--robot", "left"});
  EXPECT_EQ(stop.exit_code, 0) << stop.err;
  EXPECT_THAT(stop.out, HasSubstr("confirmed by bridge-left"));
  ASSERT_TRUE(wait_until([&] { return bridge_is("left", "stopped", true); }, 1s));
  // The right's statuses after the left's confirmation still run free: wait for a fresh one.
  const auto cycles = status_of("right")->cycle().cycles();
  ASSERT_TRUE(wait_until([&] { return status_of("right")->cycle().cycles() > cycles; }, 2s));
  EXPECT_TRUE(bridge_is("right", "running", false));
  EXPECT_THAT(bridges["right"]->err(), Not(HasSubstr("stop engaged")));

  const auto release = duo_stop({"--release", "--robot", "left"});
  EXPECT_EQ(release.exit_code, 0) << release.err;
  EXPECT_TRUE(wait_until([&] { return bridges_running(); }, 1s)) << err_of_all();
}

TEST_F(DuoStopTest, WithoutBridgesItFailsNamingThem) {
  const auto stop = duo_stop({});
  EXPECT_EQ(stop.exit_code, 1) << stop.out;
  EXPECT_THAT(stop.err, HasSubstr("not confirmed within 1000 ms by: bridge-left (no status "
                                  "heard), bridge-right (no status heard)"));
  const std::string err = duo::test::without_security_off(stop.err);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << stop.err;
}

TEST_F(DuoStopTest, ABridgeThatDoesNotConfirmIsNamedWithWhatItSaid) {
  start_bridge("left");
  ASSERT_TRUE(wait_until([&] { return bridge_is("left", "running", false); }, 20s)) << err_of_all();
  const auto stop = duo_stop({});
  EXPECT_EQ(stop.exit_code, 1) << stop.out;
  EXPECT_THAT(stop.err, HasSubstr("by: bridge-right (no status heard)"));
  EXPECT_THAT(stop.err, Not(HasSubstr("bridge-left")));
  EXPECT_TRUE(bridge_is("left", "stopped", true));
}

TEST_F(DuoStopTest, RefusesAnUnknownRobot) {
  const auto stop = duo_stop({"--robot", "charlie"});
  EXPECT_EQ(stop.exit_code, 2);
  EXPECT_THAT(stop.err, HasSubstr("--robot"));
  EXPECT_THAT(stop.err, HasSubstr("charlie"));
  EXPECT_EQ(std::count(stop.err.begin(), stop.err.end(), '\n'), 1) << stop.err;
}

// The stop outlives `duo stop`: a controller started after it, and a bridge restarted while
// the controller holds it, come up stopped; the release frees them.
TEST_F(DuoStopTest, AHolderStartedAfterTheStopComesUpStoppedUntilTheRelease) {
  start_bridge("left");
  start_bridge("right");
  ASSERT_TRUE(wait_until([&] { return bridges_running(); }, 20s)) << err_of_all();
  const auto stop = duo_stop({"--why", "people in the lab"});
  ASSERT_EQ(stop.exit_code, 0) << stop.err;

  start_controller("left");
  ASSERT_TRUE(wait_until(
      [&] {
        const auto s = controller_of("left");
        return s && s->state() == "stopped";
      },
      20s))
      << err_of_all();
  EXPECT_EQ(controller_of("left")->reason(), "stop from operator: people in the lab");

  end_bridge("left");
  start_bridge("left");
  ASSERT_TRUE(wait_until([&] { return bridge_is("left", "stopped", true); }, 20s)) << err_of_all();
  EXPECT_EQ(status_of("left")->reason(), "stop from operator: people in the lab");

  const auto release = duo_stop({"--release"});
  EXPECT_EQ(release.exit_code, 0) << release.err;
  EXPECT_TRUE(wait_until([&] { return bridges_running(); }, 1s)) << err_of_all();
  EXPECT_TRUE(wait_until(
      [&] {
        const auto s = controller_of("left");
        return s && s->state() == "idle";
      },
      2s))
      << err_of_all();
}

}  // namespace
