// The bridge's safety policy against the emulated bus: command timeout, stop, unplug and
// back, hardware alerts and reboots, wrong IDs, the servos' Bus Watchdog.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "bridge_runner.hpp"
#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/test/wait.hpp"

namespace duo::hardware_bridge {
namespace {

namespace x = xm430;
using namespace std::chrono_literals;
using duo::test::wait_until;
using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

std::filesystem::path temp_link(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("duo-bridge-test-" + std::to_string(::getpid()) + "-" + name);
}

BridgeConfig config_for(const EmulatedBus& bus) {
  BridgeConfig c;
  c.port = bus.port();
  c.reconnect_backoff_min = 0.02;
  c.reconnect_backoff_max = 0.2;
  return c;
}

//! Goal Current of servo `id` in each Sync Write the bus received, with its time.
std::vector<std::pair<std::chrono::nanoseconds, std::int16_t>> goal_currents(const EmulatedBus& bus,
                                                                             std::uint8_t id) {
  std::vector<std::pair<std::chrono::nanoseconds, std::int16_t>> out;
  for (const auto& r : bus.received()) {
    const auto& p = r.packet.params;
    if (r.packet.instruction != Instruction::kSyncWrite || p.size() < 4) continue;
    if ((p[0] | (p[1] << 8)) != x::kGoalCurrent) continue;
    for (std::size_t i = 4; i + 2 < p.size(); i += 3) {
      if (p[i] == id)
        out.emplace_back(r.time, static_cast<std::int16_t>(p[i + 1] | (p[i + 2] << 8)));
    }
  }
  return out;
}

duo::common::StopCommand stop_command(std::int64_t stamp, bool engage, std::string who,
                                      std::string why, std::string robot = "") {
  return {stamp, std::move(who), std::move(why), engage, std::move(robot)};
}

TEST(Bridge, NoTorqueCommandMeansZeroCurrentWithin60ms) {
  EmulatedBusOptions options;
  options.realtime_priority = 45;  // stamp arrivals promptly, as a servo would see them
  EmulatedBus emulator(options);   // steady clock: the same clock as the bridge's commands
  Bridge bridge(config_for(emulator));
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until([&] { return runner.samples() > 5; }, 3s));
  // Keep commanding for a while, then fall silent.
  Clock::time_point last;
  for (int i = 0; i < 10; ++i) {
    last = Clock::now();
    bridge.command(0.4, 0.4, last);
    ASSERT_TRUE(
        wait_until([&] { return emulator.servo(1).table_value(x::kGoalCurrent, 2) != 0; }, 1s));
  }
  ASSERT_TRUE(wait_until([&] { return runner.status().counters.watchdog_trips == 1; }, 1s));
  ASSERT_TRUE(
      wait_until([&] { return emulator.servo(1).table_value(x::kGoalCurrent, 2) == 0; }, 1s));
  const auto writes = goal_currents(emulator, 1);
  const auto last_command =
      std::chrono::duration_cast<std::chrono::nanoseconds>(last.time_since_epoch());
  std::optional<std::chrono::nanoseconds> first_zero;
  for (const auto& [t, current] : writes) {
    if (t > last_command && current == 0) {
      first_zero = t;
      break;
    }
  }
  ASSERT_TRUE(first_zero);
  const auto delay = std::chrono::duration<double, std::milli>(*first_zero - last_command).count();
  EXPECT_GE(delay, 49.0);  // not before the timeout: a fresh command is honoured
  EXPECT_LT(delay, 60.0);
  EXPECT_EQ(emulator.servo(1).output_torque(emulator.clock().now()), 0.0);
}

TEST(Bridge, AStopZeroesTheWheelsUntilCleared) {
  EmulatedBus emulator;
  Bridge bridge(config_for(emulator));
  test::BridgeRunner runner(bridge);
  auto keep_commanding = [&] {
    bridge.command(0.3, 0.3, Clock::now());
    return true;
  };
  ASSERT_TRUE(wait_until(
      [&] {
        keep_commanding();
        return emulator.servo(1).table_value(x::kGoalCurrent, 2) > 0;
      },
      3s));
  ASSERT_TRUE(bridge.stop(stop_command(100, true, "operator", "test")));
  EXPECT_TRUE(wait_until(
      [&] {
        keep_commanding();
        return emulator.servo(1).table_value(x::kGoalCurrent, 2) == 0 &&
               runner.status().state == BridgeState::kStopped;
      },
      1s));
  EXPECT_TRUE(runner.status().stop_engaged);
  ASSERT_TRUE(bridge.stop(stop_command(200, false, "operator", "test over")));
  EXPECT_TRUE(wait_until(
      [&] {
        keep_commanding();
        return emulator.servo(1).table_value(x::kGoalCurrent, 2) > 0;
      },
      1s));
  EXPECT_EQ(runner.status().state, BridgeState::kRunning);
}

// The latched stop (docs/control.md): the newest command addressed to this robot decides; a
// change is relayed as "bridge-<robot>" with the original stamp and reported on the status with
// the original sender's reason.
TEST(Bridge, TheLatchedStopIsAddressedRelayedAndShownOnTheStatus) {
  EmulatedBus emulator;
  Bridge bridge(config_for(emulator));  // robot "left"
  test::BridgeRunner runner(bridge);
  auto keep_commanding = [&] {
    bridge.command(0.3, 0.3, Clock::now());
    return true;
  };
  ASSERT_TRUE(wait_until(
      [&] { return keep_commanding() && emulator.servo(1).table_value(x::kGoalCurrent, 2) > 0; },
      3s));
  EXPECT_FALSE(bridge.stop_relay());
  EXPECT_FALSE(bridge.stop(stop_command(100, true, "operator", "for right only", "right")));
  EXPECT_TRUE(bridge.stop(stop_command(100, true, "operator", "check the net", "left")));
  const auto relay = bridge.stop_relay();
  ASSERT_TRUE(relay);
  EXPECT_EQ(relay->stamp_ns, 100);
  EXPECT_TRUE(relay->engage);
  EXPECT_EQ(relay->who, "bridge-left");
  EXPECT_EQ(relay->robot, "left");
  EXPECT_EQ(relay->why, "relay of operator: check the net");
  EXPECT_FALSE(bridge.stop(*relay));  // its own relay, heard back
  EXPECT_TRUE(wait_until(
      [&] {
        keep_commanding();
        const auto s = runner.status();
        return emulator.servo(1).table_value(x::kGoalCurrent, 2) == 0 &&
               s.state == BridgeState::kStopped && s.stop_engaged;
      },
      1s));
  EXPECT_EQ(runner.status().reason, "stop from operator: check the net");
  // Released; the stop's relay from the controller arriving late changes nothing.
  EXPECT_TRUE(bridge.stop(stop_command(200, false, "operator", "carry on")));
  EXPECT_FALSE(
      bridge.stop(stop_command(100, true, "controller-left", "relay of operator: x", "left")));
  EXPECT_TRUE(wait_until(
      [&] {
        keep_commanding();
        const auto s = runner.status();
        return emulator.servo(1).table_value(x::kGoalCurrent, 2) > 0 &&
               s.state == BridgeState::kRunning && !s.stop_engaged;
      },
      1s));
  EXPECT_EQ(bridge.stop_relay()->stamp_ns, 200);
  EXPECT_FALSE(bridge.stop_relay()->engage);
}

// A stop engaged before the wheels are even found holds them at zero from the first cycle.
TEST(Bridge, AStopEngagedBeforeTheWheelsAnswerHoldsFromTheFirstCycle) {
  EmulatedBus emulator;
  Bridge bridge(config_for(emulator));
  ASSERT_TRUE(bridge.stop(stop_command(100, true, "operator", "not yet")));
  bridge.command(0.3, 0.3, Clock::now());
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kStopped; }, 3s));
  for (int i = 0; i < 20; ++i) {
    bridge.command(0.3, 0.3, Clock::now());
    EXPECT_EQ(emulator.servo(1).table_value(x::kGoalCurrent, 2), 0);
  }
  EXPECT_TRUE(runner.status().stop_engaged);
}

TEST(Bridge, RefusesNonFiniteCommands) {
  EmulatedBus emulator;
  Bridge bridge(config_for(emulator));
  EXPECT_FALSE(bridge.command(std::nan(""), 0.0, Clock::now()));
  EXPECT_FALSE(bridge.command(0.0, INFINITY, Clock::now()));
  EXPECT_TRUE(bridge.command(0.0, 0.0, Clock::now()));
}

TEST(Bridge, RecoversWhenThePortIsUnpluggedAndComesBack) {
  EmulatedBusOptions options;
  options.link = temp_link("unplug");
  EmulatedBus emulator(options);
  Bridge bridge(config_for(emulator));
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kRunning; }, 3s));
  emulator.unplug();
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kDisconnected; }, 3s));
  EXPECT_THAT(runner.status().reason, HasSubstr(options.link.string()));
  // Re-initialised on return: the new servos (RAM reset) end up in current mode, torque on.
  emulator.servo(1).reboot(emulator.clock().now());
  emulator.servo(2).reboot(emulator.clock().now());
  emulator.plug();
  ASSERT_TRUE(wait_until(
      [&] {
        return runner.status().state == BridgeState::kRunning &&
               runner.status().counters.reconnects == 1;
      },
      5s));
  EXPECT_EQ(emulator.servo(1).table_value(x::kTorqueEnable, 1), 1);
  EXPECT_EQ(emulator.servo(2).table_value(x::kTorqueEnable, 1), 1);
  const auto before = runner.samples();
  EXPECT_TRUE(wait_until([&] { return runner.samples() > before + 10; }, 2s));
}

TEST(Bridge, AnAlertIsReadLoggedRebootedAndReinitialised) {
  EmulatedBus emulator;
  Bridge bridge(config_for(emulator));
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kRunning; }, 3s));
  emulator.servo(2).inject_hardware_error(x::kOverloadError | x::kOverheatingError);
  ASSERT_TRUE(wait_until([&] { return runner.status().counters.reboots == 1; }, 2s));
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kRunning; }, 3s));
  EXPECT_EQ(emulator.servo(2).table_value(x::kHardwareErrorStatus, 1), 0);
  EXPECT_EQ(emulator.servo(2).table_value(x::kTorqueEnable, 1), 1);
}

TEST(Bridge, AnAlertIsPublishedAndTheBridgeStaysInFaultWhenRebootsAreOff) {
  EmulatedBus emulator;
  auto config = config_for(emulator);
  config.reboot_on_hardware_error = false;
  Bridge bridge(config);
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kRunning; }, 3s));
  emulator.servo(2).inject_hardware_error(x::kOverloadError);
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kFault; }, 2s));
  const auto s = runner.status();
  EXPECT_THAT(s.reason, HasSubstr("servo ID 2"));
  EXPECT_THAT(s.reason, HasSubstr("overload"));
  EXPECT_TRUE(s.alert[1]);
  EXPECT_EQ(s.servos[1].hardware_error, x::kOverloadError);
  EXPECT_EQ(s.counters.reboots, 0u);
  // It keeps cycling (joint states flow) with the wheels at zero.
  const auto before = runner.samples();
  EXPECT_TRUE(wait_until(
      [&] {
        bridge.command(0.5, 0.5, Clock::now());
        return runner.samples() > before + 10;
      },
      2s));
  EXPECT_EQ(emulator.servo(1).table_value(x::kGoalCurrent, 2), 0);
}

TEST(Bridge, AWrongIdIsAClearFaultAndItKeepsTrying) {
  EmulatedBus emulator;
  RobotDescription robot;
  robot.right.servo_id = 3;
  Bridge bridge(config_for(emulator), robot);
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until(
      [&] {
        return runner.status().state == BridgeState::kFault &&
               runner.status().counters.retries >= 2;
      },
      5s));
  EXPECT_THAT(runner.status().reason, HasSubstr("no reply from servo ID 3"));
  EXPECT_THAT(runner.status().reason, HasSubstr(emulator.port()));
}

TEST(Bridge, ReArmsTheServosBusWatchdogAfterAStall) {
  EmulatedBus emulator;
  Bridge bridge(config_for(emulator));
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until([&] { return runner.status().state == BridgeState::kRunning; }, 3s));
  runner.pause(true);  // the bridge hangs: only the servos' own watchdog can stop them
  ASSERT_TRUE(wait_until(
      [&] {
        emulator.servo(1).output_torque(emulator.clock().now());
        return emulator.servo(1).watchdog_tripped();
      },
      2s));
  runner.pause(false);
  ASSERT_TRUE(wait_until(
      [&] {
        return runner.status().counters.servo_watchdog_trips >= 1 &&
               !emulator.servo(1).watchdog_tripped();
      },
      2s));
  EXPECT_TRUE(wait_until(
      [&] {
        bridge.command(0.2, 0.2, Clock::now());
        return emulator.servo(1).table_value(x::kGoalCurrent, 2) > 0;
      },
      1s));
}

TEST(Bridge, OdometryFollowsTheWheels) {
  EmulatedBus emulator;
  Bridge bridge(config_for(emulator));
  test::BridgeRunner runner(bridge);
  ASSERT_TRUE(wait_until([&] { return runner.samples() > 3; }, 3s));
  // Both wheels one turn forward (the right one is mirrored: its shaft turns backwards).
  const double turn = 2 * std::numbers::pi;
  const auto s1 = emulator.servo(1).shaft_state();
  const auto s2 = emulator.servo(2).shaft_state();
  emulator.servo(1).set_shaft_state({s1.angle + turn, 0});
  emulator.servo(2).set_shaft_state({s2.angle - turn, 0});
  ASSERT_TRUE(
      wait_until([&] { return std::abs(runner.sample().odometry.x - turn * 0.033) < 1e-3; }, 2s));
  EXPECT_NEAR(runner.sample().odometry.y, 0.0, 1e-9);
  EXPECT_NEAR(runner.sample().odometry.theta, 0.0, 1e-9);
}

//! The refusal of a `bridge:` section given as YAML text, or "accepted".
std::string refusal(const std::string& bridge_yaml) {
  try {
    duo::config::read_text<BridgeConfig>("bridge: " + bridge_yaml + "\n", "b.yaml", "bridge");
  } catch (const duo::config::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(BridgeConfig, TheDeployedFileIsTheDefaultsAndHoldsNoRobotNumbers) {
  const std::string file = std::string(DUO_SOURCE_DIR) + "/deploy/config/duo-bridge.yaml";
  const auto c = load_bridge_config(file);
  EXPECT_EQ(duo::config::to_yaml(c, "bridge"), duo::config::to_yaml(BridgeConfig{}, "bridge"));
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"wheel_radius", "wheel_separation", "torque_constant", "max_current",
                          "model_number", "joint:", "reverse:", "id:"}) {
    EXPECT_EQ(text.find(key), std::string::npos) << key << " belongs to the robot description";
  }
}

TEST(BridgeConfig, AnUnknownKeyIsRefusedWithASuggestion) {
  EXPECT_EQ(refusal("{comand_timeout: 0.05}"),
            "error: b.yaml: bridge.comand_timeout: unknown key (did you mean 'command_timeout'?)");
  EXPECT_EQ(refusal("{servos: {bus_watchdg: 0.1}}"),
            "error: b.yaml: bridge.servos.bus_watchdg: unknown key (did you mean "
            "'bus_watchdog'?)");
  // The robot's numbers moved to the robot description: the bridge's file refuses them.
  EXPECT_THAT(refusal("{odometry: {wheel_radius: 0.033}}"),
              HasSubstr("error: b.yaml: bridge.odometry: unknown key"));
}

TEST(BridgeConfig, AValueOutOfRangeIsRefusedWithItsRange) {
  EXPECT_EQ(refusal("{cycle_rate: 5}"),
            "error: b.yaml: bridge.cycle_rate: must be in [10, 2000] Hz, got 5");
  EXPECT_EQ(refusal("{servos: {bus_watchdog: 0.001}}"),
            "error: b.yaml: bridge.servos.bus_watchdog: must be in [0.02, 2.54] s, got 0.001");
  EXPECT_EQ(refusal("{baud: 1234}"),
            "error: b.yaml: bridge.baud: must be a standard rate between 9600 and 4000000, "
            "got 1234");
}

TEST(BridgeConfig, RulesAcrossFieldsAreRefusedAtTheirKey) {
  EXPECT_EQ(refusal("{command_timeout: 0.2}"),
            "error: b.yaml: bridge.command_timeout: must be shorter than servos.bus_watchdog "
            "(0.1 s)");
  EXPECT_EQ(refusal("{cycle_rate: 50, odom_rate: 100}"),
            "error: b.yaml: bridge.odom_rate: must be at most cycle_rate");
  EXPECT_EQ(refusal("{reconnect_backoff_min: 3}"),
            "error: b.yaml: bridge.reconnect_backoff_max: must be at least reconnect_backoff_min");
  // The same rules hold for a config built in code.
  BridgeConfig c;
  c.command_timeout = 0.2;
  EXPECT_THROW(Bridge{c}, duo::config::ConfigError);
}

TEST(BridgeConfig, TheDriverAndOdometryComeFromTheRobotDescription) {
  RobotDescription robot;
  robot.left.servo_id = 7;
  robot.right.joint = "starboard";
  robot.wheel_radius = 0.05;
  BridgeConfig bridge;
  bridge.servos.init_retries = 5;
  const auto d = driver_config(bridge, robot);
  EXPECT_EQ(d.wheels[0].id, 7);
  EXPECT_EQ(d.wheels[1].joint, "starboard");
  EXPECT_TRUE(d.wheels[1].reverse);
  EXPECT_EQ(d.torque_constant, robot.torque_constant);
  EXPECT_EQ(d.model_number, 1030);
  EXPECT_EQ(d.servos.init_retries, 5);
  EXPECT_EQ(odometry_config(robot).wheel_radius, 0.05);
  // The XM430's Current Limit range is the driver's rule, refused at the description's key.
  robot.max_current = 5;
  try {
    (void)driver_config(bridge, robot, "robot.yaml");
    FAIL();
  } catch (const duo::config::ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "error: robot.yaml: robot.max_current: must be in (0, 3.20917] A, "
                 "got 5");
  }
}

TEST(WheelOdometry, DrivesAnArcAndSpinsInPlace) {
  WheelOdometry odom(odometry_config(RobotDescription{}));
  odom.update(0, 0, 0, 0);
  // Spin in place: left back, right forward by the same angle -> theta = 2 r a / b.
  odom.update(-1.0, 1.0, -1.0, 1.0);
  EXPECT_NEAR(odom.state().theta, 2 * 0.033 / 0.287, 1e-12);
  EXPECT_NEAR(odom.state().x, 0.0, 1e-12);
  EXPECT_NEAR(odom.state().angular, 2 * 0.033 / 0.287, 1e-12);
  EXPECT_NEAR(odom.state().linear, 0.0, 1e-12);
  // A quarter circle of radius R in 100 steps ends at (R, R) relative to its start frame.
  WheelOdometry arc(odometry_config(RobotDescription{}));
  arc.update(0, 0, 0, 0);
  const double R = 1.0, b = 0.287, r = 0.033;
  const double quarter = std::numbers::pi / 2;
  for (int i = 1; i <= 100; ++i) {
    const double a = quarter * i / 100;
    arc.update((R - b / 2) * a / r, (R + b / 2) * a / r, 0, 0);
  }
  EXPECT_NEAR(arc.state().x, R, 1e-9);
  EXPECT_NEAR(arc.state().y, R, 1e-9);
  EXPECT_NEAR(arc.state().theta, quarter, 1e-12);
}

}  // namespace
}  // namespace duo::hardware_bridge
