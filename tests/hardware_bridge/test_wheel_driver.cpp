// The XM430 wheel driver against the emulated bus on a real pty.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/hardware_bridge/bridge_config.hpp"  // driver_config(): the built-in robot
#include "duo/hardware_bridge/wheel_driver.hpp"

namespace duo::hardware_bridge {
namespace {

namespace x = xm430;
using ::testing::HasSubstr;

Bytes le(std::int32_t v, std::size_t n) { return le_bytes(static_cast<std::uint32_t>(v), n); }

struct Rig {
  explicit Rig(EmulatedBusOptions options = {}, int baud = 1'000'000)
      : emulator(std::move(options)),
        bus(std::make_unique<SerialPort>(emulator.port(), baud), std::chrono::milliseconds(5)),
        driver(bus, driver_config({}, {})) {}  // the built-in robot
  EmulatedBus emulator;
  DynamixelBus bus;
  WheelDriver driver;
};

std::vector<std::string> wire_sent_to(const EmulatedBus& bus, std::uint8_t id) {
  std::vector<std::string> out;
  for (const auto& r : bus.received()) {
    if (r.packet.id == id) out.push_back(to_hex(r.packet.wire));
  }
  return out;
}

TEST(WheelDriver, InitSequenceIsWhatTheIssueAsksInOrder) {
  Rig rig;
  rig.driver.initialize();
  const std::vector<std::string> expected_id1 = {
      to_hex(make_ping(1)),
      to_hex(make_write(1, x::kTorqueEnable, le(0, 1))),
      to_hex(make_read(1, x::kHardwareErrorStatus, 1)),
      to_hex(make_write(1, x::kBusWatchdog, le(0, 1))),
      to_hex(make_write(1, x::kOperatingMode, le(0, 1))),
      to_hex(make_write(1, x::kDriveMode, le(0, 1))),
      to_hex(make_write(1, x::kReturnDelayTime, le(0, 1))),
      to_hex(make_read(1, x::kCurrentLimit, 2)),
      to_hex(make_write(1, x::kGoalCurrent, le(0, 2))),
      to_hex(make_write(1, x::kBusWatchdog, le(5, 1))),
      to_hex(make_write(1, x::kTorqueEnable, le(1, 1))),
  };
  EXPECT_EQ(wire_sent_to(rig.emulator, 1), expected_id1);
  // The mirrored right wheel gets Drive Mode reverse.
  const auto id2 = wire_sent_to(rig.emulator, 2);
  EXPECT_THAT(id2, ::testing::Contains(to_hex(make_write(2, x::kDriveMode, le(1, 1)))));
  // Both pinged before anything else is written.
  const auto all = rig.emulator.received();
  ASSERT_GE(all.size(), 2u);
  EXPECT_EQ(all[0].packet.instruction, Instruction::kPing);
  EXPECT_EQ(all[1].packet.instruction, Instruction::kPing);
  // And the SDK's golden bytes for the same steps.
  EXPECT_EQ(expected_id1[1], "FF FF FD 00 01 06 00 03 40 00 00 DE E6");
  EXPECT_EQ(expected_id1[4], "FF FF FD 00 01 06 00 03 0B 00 00 42 E3");
  EXPECT_EQ(expected_id1[6], "FF FF FD 00 01 06 00 03 09 00 00 69 63");
  EXPECT_EQ(expected_id1[10], "FF FF FD 00 01 06 00 03 40 00 01 DB 66");
  for (std::uint8_t id : {1, 2}) {
    auto& s = rig.emulator.servo(id);
    EXPECT_EQ(s.table_value(x::kTorqueEnable, 1), 1);
    EXPECT_EQ(s.table_value(x::kOperatingMode, 1), 0);
    EXPECT_EQ(s.table_value(x::kReturnDelayTime, 1), 0);
    EXPECT_EQ(s.table_value(x::kGoalCurrent, 2), 0);
  }
}

TEST(WheelDriver, ACycleIsOneSyncWriteAndOneFastSyncReadOf72Bytes) {
  Rig rig;
  rig.driver.initialize();
  rig.emulator.clear_received();
  const auto result = rig.driver.cycle(0.0, 0.0);
  ASSERT_TRUE(result.ok);
  EXPECT_EQ(result.bytes, 72u);
  EXPECT_TRUE(rig.driver.fast_sync_read());
  const auto sent = rig.emulator.received();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(to_hex(sent[0].packet.wire),
            "FF FF FD 00 FE 0D 00 83 66 00 02 00 01 00 00 02 00 00 0A 01");
  EXPECT_EQ(to_hex(sent[1].packet.wire), "FF FF FD 00 FE 09 00 8A 7E 00 0A 00 01 02 BB 1A");
}

TEST(WheelDriver, FallsBackToSyncReadWhenAServoLacksFastSyncRead) {
  EmulatedBusOptions options;
  options.servos[1].firmware_version = 44;
  Rig rig(options);
  rig.driver.initialize();
  auto first = rig.driver.cycle(0.0, 0.0);
  EXPECT_TRUE(first.ok);  // the fallback happens within the cycle
  EXPECT_FALSE(rig.driver.fast_sync_read());
  rig.emulator.clear_received();
  const auto result = rig.driver.cycle(0.1, 0.1);
  ASSERT_TRUE(result.ok);
  // 20 sync write + 16 sync read + 2 x 21 replies.
  EXPECT_EQ(result.bytes, 78u);
  const auto sent = rig.emulator.received();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[1].packet.instruction, Instruction::kSyncRead);
}

TEST(WheelDriver, TorqueComesOutOfTheServoAsCommandedAndMirroredOnTheRight) {
  Rig rig;
  rig.driver.initialize();
  ASSERT_TRUE(rig.driver.cycle(0.5, 0.5).ok);
  const auto now = rig.emulator.clock().now();
  const double quantum = x::kCurrentUnitA * x::kTorqueConstantNmPerA;
  EXPECT_NEAR(rig.emulator.servo(1).output_torque(now), 0.5, quantum);
  EXPECT_NEAR(rig.emulator.servo(2).output_torque(now), -0.5, quantum);  // mirrored shaft
  const auto result = rig.driver.cycle(0.5, 0.5);
  EXPECT_NEAR(result.wheels[0].torque, 0.5, quantum);
  EXPECT_NEAR(result.wheels[1].torque, 0.5, quantum);
}

TEST(WheelDriver, TorqueIsClampedToTheCurrentLimit) {
  Rig rig;
  rig.driver.initialize();
  const auto limit = rig.driver.current_limit_units();
  EXPECT_EQ(limit, static_cast<std::int16_t>(std::floor(x::kStallCurrentA / x::kCurrentUnitA)));
  EXPECT_EQ(rig.driver.current_units(100.0), limit);
  EXPECT_EQ(rig.driver.current_units(-100.0), -limit);
  EXPECT_EQ(rig.driver.current_units(std::nan("")), 0);
  ASSERT_TRUE(rig.driver.cycle(100.0, -100.0).ok);
  EXPECT_EQ(rig.emulator.servo(1).table_value(x::kGoalCurrent, 2), limit);
}

TEST(WheelDriver, ReportsVelocityAndUnwrapsTheAngleAcrossThe32BitCounter) {
  Rig rig;
  const double rad_per_tick = 2 * std::numbers::pi / x::kPositionUnitsPerRev;
  rig.emulator.servo(1).set_shaft_state({2147483000.0 * rad_per_tick, 10.0});
  rig.driver.initialize();
  auto r = rig.driver.cycle(0, 0);
  ASSERT_TRUE(r.ok);
  const double start = r.wheels[0].angle;
  EXPECT_NEAR(start, 2147483000.0 * rad_per_tick, rad_per_tick);
  EXPECT_NEAR(r.wheels[0].velocity, 10.0, x::kVelocityUnitRpm * 2 * std::numbers::pi / 60);
  // 1300 ticks on: past 2^31 - 1, where the counter wraps to negative.
  rig.emulator.servo(1).set_shaft_state({2147484300.0 * rad_per_tick, 10.0});
  r = rig.driver.cycle(0, 0);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(rig.emulator.servo(1).table_value(x::kPresentPosition, 4) < 0, true);
  EXPECT_NEAR(r.wheels[0].angle - start, 1300 * rad_per_tick, 1e-9);
}

TEST(WheelDriver, AMissingServoIsAClearErrorNamingThePortAndTheId) {
  Rig rig;
  rig.emulator.servo(2).set_responding(false);
  try {
    rig.driver.initialize();
    FAIL() << "initialize() should have thrown";
  } catch (const DriverError& e) {
    EXPECT_EQ(e.id(), 2);
    EXPECT_THAT(e.what(), HasSubstr("servo ID 2"));
    EXPECT_THAT(e.what(), HasSubstr(rig.emulator.port()));
  }
}

TEST(WheelDriver, AWrongBaudIsAClearErrorNamingTheBaud) {
  Rig rig({}, 57600);
  try {
    rig.driver.initialize();
    FAIL() << "initialize() should have thrown";
  } catch (const DriverError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no reply from servo ID 1"));
    EXPECT_THAT(e.what(), HasSubstr("57600 baud"));
  }
}

TEST(WheelDriver, AServoInHardwareErrorIsReportedAndAlertsShowInTheCycle) {
  Rig rig;
  rig.driver.initialize();
  rig.emulator.servo(2).inject_hardware_error(x::kOverloadError);
  const auto r = rig.driver.cycle(0.2, 0.2);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.alert);
  EXPECT_FALSE(r.wheels[0].error.alert);
  EXPECT_TRUE(r.wheels[1].error.alert);
  rig.driver.read_health(0);
  EXPECT_EQ(rig.driver.health()[1].hardware_error, x::kOverloadError);
  // Re-initialising refuses a servo in error, naming it; a reboot clears it.
  try {
    rig.driver.initialize();
    FAIL();
  } catch (const DriverError& e) {
    EXPECT_EQ(e.hardware_error(), x::kOverloadError);
    EXPECT_THAT(e.what(), HasSubstr("overload"));
  }
  rig.driver.reboot(1);
  rig.driver.initialize();
  EXPECT_FALSE(rig.driver.cycle(0, 0).alert);
}

TEST(WheelDriver, HealthReadsVoltageTemperatureAndAWatchdogTrip) {
  auto clock = std::make_shared<ManualEmulatorClock>(std::chrono::seconds(1));
  EmulatedBusOptions options;
  options.clock = clock;
  Rig rig(options);
  rig.emulator.servo(1).set_input_voltage(11.7);
  rig.emulator.servo(2).set_temperature(41);
  rig.driver.initialize();
  rig.driver.read_health(1);
  EXPECT_NEAR(rig.driver.health()[0].voltage, 11.7, 1e-9);
  EXPECT_EQ(rig.driver.health()[1].temperature, 41);
  clock->advance(std::chrono::milliseconds(150));  // the bridge went quiet for 150 ms
  rig.driver.read_health(0);
  EXPECT_TRUE(rig.driver.health()[0].watchdog_tripped);
  rig.driver.rearm_watchdog(0);
  rig.driver.rearm_watchdog(1);
  ASSERT_TRUE(rig.driver.cycle(0.3, 0.3).ok);
  EXPECT_GT(rig.emulator.servo(1).output_torque(clock->now()), 0.0);
}

std::string refusal(const WheelDriverConfig& c) {
  try {
    duo::config::validate(c, "test");
  } catch (const duo::config::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(WheelDriverConfig, RefusesNonsense) {
  const WheelDriverConfig good = driver_config({}, {});
  EXPECT_EQ(refusal(good), "accepted");
  auto c = good;
  c.wheels[1].id = 1;
  EXPECT_EQ(refusal(c), "error: test: right.servo_id: must differ from left.servo_id");
  c = good;
  c.servos.bus_watchdog = 0.001;
  EXPECT_EQ(refusal(c), "error: test: servos.bus_watchdog: must be in [0.02, 2.54] s, got 0.001");
  c = good;
  c.max_current = 5;
  EXPECT_EQ(refusal(c), "error: test: max_current: must be in (0, 3.20917] A, got 5");
  EXPECT_EQ(refusal(WheelDriverConfig{}), "error: test: left.joint: must not be empty");
}

TEST(SerialPort, RefusesANonStandardBaudAndAMissingDevice) {
  EXPECT_THROW(SerialPort("/dev/null", 1234567), std::invalid_argument);
  try {
    SerialPort port("/nonexistent/ttyUSB9", 1'000'000);
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/ttyUSB9"));
    EXPECT_TRUE(e.disconnected());
  }
}

TEST(SerialPort, SetsHighBaudRatesOnThePty) {
  EmulatedBus emulator;
  for (int baud : {57600, 1'000'000, 2'000'000, 3'000'000, 4'000'000}) {
    SerialPort port(emulator.port(), baud);
    EXPECT_EQ(port.baud(), baud);
    EXPECT_NEAR(port.byte_time(), 10.0 / baud, 1e-15);
  }
}

TEST(SerialPort, ASecondOpenOfTheSamePortIsRefused) {
  EmulatedBus emulator;
  SerialPort first(emulator.port(), 1'000'000);
  EXPECT_THROW(SerialPort(emulator.port(), 1'000'000), SerialError);
}

TEST(SerialPort, AnUnpluggedPortHangsUp) {
  EmulatedBus emulator;
  SerialPort port(emulator.port(), 1'000'000);
  emulator.unplug();
  std::uint8_t buf[16];
  EXPECT_THROW(
      {
        port.write(make_ping(1));
        port.read(buf, std::chrono::milliseconds(50));
      },
      SerialError);
}

}  // namespace
}  // namespace duo::hardware_bridge
