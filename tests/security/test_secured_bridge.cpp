// DDS Security on a duo-bridge driving emulated XM430s (docs/security.md): the controller's
// identity drives the wheels; a participant without a certificate, one with another lab's, one
// with permissions it signed itself and one whose permissions lack wheel torque on this domain
// each publish wheel torque at 100 Hz for 4 s and move nothing, and the bridge logs each refusal
// naming the participant (those that did not authenticate are kept out of the graph); the
// monitor's identity can echo the bridge's status but not publish torque.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "duo/common/dds_security.hpp"
#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/hardware_bridge/control_table.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"
#include "test_keystores.hpp"

namespace {

namespace fs = std::filesystem;
namespace hb = duo::hardware_bridge;
using duo::services::QosProfile;
using duo::test::Process;
using duo::test::test_keystores;
using duo::test::wait_until;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;

// The wheels' command of a steady 0.3 N m, at 100 Hz (inside the bridge's 50 ms timeout), 400
// times: four seconds of commands, past the bridge's patience with a peer that does not
// authenticate (3 s).
const std::vector<std::string> kTorque = {"topic",
                                          "pub",
                                          "/duo/left/wheel_torque",
                                          "duo_msgs/msg/WheelTorque",
                                          "{stamp: now, left: 0.3, right: 0.3}",
                                          "--rate",
                                          "100",
                                          "--times",
                                          "200"};

class SecuredBridgeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& keys = test_keystores();
    // This test's own node reads the bridge's status as the monitor does.
    duo::app::set_dds_security(duo::app::DdsSecurity{keys.ours.string(), "monitor", "the test"});
    hb::EmulatedBusOptions options;
    options.link =
        fs::temp_directory_path() / ("duo-secured-bridge-" + std::to_string(::getpid()) + "-left");
    bus = std::make_unique<hb::EmulatedBus>(options);
    node = std::make_unique<duo::services::Node>("secured_bridge_test", "/", lease.id());
    status = node->create_subscription<duo_msgs::msg::BridgeStatus>("/duo/left/bridge_status",
                                                                    QosProfile::reliable());
    bridge = std::make_unique<Process>(std::vector<std::string>{
        duo::test::bin("duo-bridge"), "--robot", "left", "--port", bus->port(), "--domain",
        std::to_string(lease.id()), "--security", keys.ours.string()});
    ASSERT_TRUE(wait_until(
        [&] {
          const auto s = status->latest();
          return s && s->state() == "running";
        },
        20s))
        << bridge->err();
  }
  void TearDown() override { duo::app::set_dds_security(std::nullopt); }

  std::int64_t goal_current(std::uint8_t id) const {
    return bus->servo(id).table_value(hb::xm430::kGoalCurrent, 2);
  }

  //! `duo ARGS` on the test's domain, with `security` (a keystore, or "off") and `identity`.
  std::vector<std::string> duo(std::vector<std::string> args, const std::string& security,
                               const std::string& identity = "") const {
    args.insert(args.begin(), duo::test::bin("duo"));
    args.insert(args.end(), {"--domain", std::to_string(lease.id()), "--security", security});
    if (!identity.empty()) args.insert(args.end(), {"--identity", identity});
    return args;
  }

  //! Runs an intruder's four seconds of torque commands: the wheels never move while it
  //! sends, and the bridge says why it refused it (`refusal`), naming its participant. One whose
  //! identity is valid (`authenticates`) is refused only after its handshake, which Fast DDS
  //! 2.9.1 sometimes never completes (docs/security.md, "Known limitation": the bridge then says
  //! it has not authenticated): it is tried again, at most three times in all.
  void expect_moves_nothing(const std::string& security, const std::string& identity,
                            const std::string& refusal, bool authenticates = false) {
    const auto refused = [&] {
      const std::string err = bridge->err();
      return err.find(refusal) != std::string::npos &&
             err.find("(\"/duo/_duo_topic_pub_raw\")") != std::string::npos;
    };
    for (int attempt = 1; attempt <= (authenticates ? 3 : 1); ++attempt) {
      Process intruder(duo(kTorque, security, identity));
      // One that did not authenticate is no part of the graph our monitor sees meanwhile.
      // Our monitor's own handshake with the bridge can stall too (the same limitation):
      // a new monitor process is a new handshake, at most three.
      std::string listed;
      for (int look = 0; look < 3 && listed.find("/duo/left/bridge") == std::string::npos; ++look) {
        const auto nodes = duo::test::run(
            duo({"node", "list", "--wait", "3"}, test_keystores().ours.string(), "monitor"), 30s);
        EXPECT_EQ(nodes.exit_code, 0) << nodes.err;
        listed = nodes.out;
      }
      EXPECT_THAT(listed, HasSubstr("/duo/left/bridge"));
      if (!authenticates) {
        EXPECT_THAT(listed, Not(HasSubstr("_duo_topic_pub")));
      }
      bool moved = false;
      // Watches the wheels' command until the intruder has sent its last.
      EXPECT_TRUE(wait_until(
          [&] {
            moved = moved || goal_current(1) != 0 || goal_current(2) != 0;
            return !intruder.running();
          },
          30s));
      EXPECT_FALSE(moved) << intruder.err() << bridge->err();
      EXPECT_EQ(intruder.wait(10s), 0) << intruder.err();
      if (wait_until(refused, 10s)) return;
    }
    ADD_FAILURE() << "no \"" << refusal << "\" naming the intruder in:\n" << bridge->err();
  }

  duo::test::DomainLease lease;
  std::unique_ptr<hb::EmulatedBus> bus;
  std::unique_ptr<duo::services::Node> node;
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::BridgeStatus>> status;
  std::unique_ptr<Process> bridge;
};

TEST_F(SecuredBridgeTest, TheControllersIdentityDrivesTheWheels) {
  // A handshake Fast DDS 2.9.1 never completes (docs/security.md, "Known limitation": one side
  // then says the other has not authenticated) is tried again, at most three times in all;
  // anything else that keeps the wheels still fails at once.
  for (int attempt = 1; attempt <= 3; ++attempt) {
    Process controller(duo(kTorque, test_keystores().ours.string(), "controller-left"));
    const bool moved =
        wait_until([&] { return goal_current(1) != 0 && goal_current(2) != 0; }, 20s);
    const bool stalled = controller.err().find("has not authenticated") != std::string::npos ||
                         bridge->err().find("has not authenticated") != std::string::npos;
    if (moved) {
      EXPECT_EQ(controller.wait(10s), 0) << controller.err();
      return;
    }
    ASSERT_TRUE(stalled) << "the wheels never moved:\n" << controller.err() << bridge->err();
    std::cerr << "attempt " << attempt << ": the handshake stalled; trying again\n";
  }
  ADD_FAILURE() << "the handshake stalled three times:\n" << bridge->err();
}

TEST_F(SecuredBridgeTest, AParticipantWithoutACertificateMovesNothing) {
  expect_moves_nothing("off", "", "it did not authenticate");
}

TEST_F(SecuredBridgeTest, AParticipantWithAnotherLabsCertificateMovesNothing) {
  // Refused by whichever side checks the other's certificate first: by the bridge ("it did not
  // authenticate"), or by the intruder, and then the bridge says it never authenticated.
  expect_moves_nothing(test_keystores().theirs.string(), "controller-left", "authenticate");
}

TEST_F(SecuredBridgeTest, OurMonitorWithPermissionsItSignedItselfMovesNothing) {
  expect_moves_nothing(test_keystores().forged.string(), "monitor",
                       "its permissions are not signed by this keystore's permissions CA");
}

TEST_F(SecuredBridgeTest, OurMonitorWhosePermissionsLackWheelTorqueHereMovesNothing) {
  expect_moves_nothing(test_keystores().other_domain_grant.string(), "monitor",
                       "rt/duo/left/wheel_torque topic not found in allow rule",
                       /*authenticates=*/true);
}

TEST_F(SecuredBridgeTest, TheMonitorEchoesTheBridgeButMayNotPublishWheelTorque) {
  const std::string ours = test_keystores().ours.string();
  const auto echo =
      duo::test::run(duo({"topic", "echo", "/duo/left/bridge_status", "--once", "--field", "state"},
                         ours, "monitor"),
                     30s);
  EXPECT_EQ(echo.exit_code, 0) << echo.err;
  EXPECT_THAT(echo.out, HasSubstr("running"));
  const auto pub = duo::test::run(duo(kTorque, ours, "monitor"), 30s);
  EXPECT_EQ(pub.exit_code, 2) << pub.err;
  EXPECT_THAT(pub.err, HasSubstr("error: identity monitor may not publish "
                                 "rt/duo/left/wheel_torque"));
  EXPECT_EQ(goal_current(1), 0);
  EXPECT_EQ(goal_current(2), 0);
}

}  // namespace
