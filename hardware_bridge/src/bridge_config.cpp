#include "duo/hardware_bridge/bridge_config.hpp"

#include <cmath>
#include <stdexcept>

#include "duo/hardware_bridge/serial_port.hpp"
#include "duo/common/config.hpp"

namespace duo::hardware_bridge {

void BridgeConfig::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("bridge config: " + what); };
  if (robot.empty()) fail("robot must not be empty");
  if (port.empty()) fail("port must not be empty");
  if (!is_standard_baud(baud)) {
    fail("baud " + std::to_string(baud) + " is not a standard rate between 9600 and 4000000");
  }
  try {
    driver.validate();
    odometry.validate();
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  if (!(cycle_rate >= 10 && cycle_rate <= 2000)) fail("cycle_rate must be in [10, 2000] Hz");
  if (!(odom_rate > 0 && odom_rate <= cycle_rate)) fail("odom_rate must be in (0, cycle_rate]");
  if (!(status_rate > 0 && status_rate <= cycle_rate)) {
    fail("status_rate must be in (0, cycle_rate]");
  }
  if (!(command_timeout > 0 && command_timeout <= 1.0)) fail("command_timeout must be in (0, 1] s");
  if (!(command_timeout < driver.bus_watchdog)) {
    // The bridge's own timeout must act before the servo's watchdog, which needs a re-arm.
    fail("command_timeout must be shorter than the bus watchdog");
  }
  if (!(reply_margin >= 0 && reply_margin <= 0.1)) fail("reply_margin must be in [0, 0.1] s");
  if (max_missed_cycles < 1) fail("max_missed_cycles must be >= 1");
  if (!(reconnect_backoff_min > 0 && reconnect_backoff_max >= reconnect_backoff_min)) {
    fail("reconnect backoff must be 0 < min <= max");
  }
  if (max_reboots < 0) fail("max_reboots must be >= 0");
  if (!(health_period > 0)) fail("health_period must be > 0 s");
  if (realtime_priority < 0 || realtime_priority > 99) fail("realtime_priority must be in [0, 99]");
}

namespace {

void read_wheel(duo::config::Section& s, WheelConfig& wheel) {
  int id = wheel.id;
  s.read("id", id);
  if (id < 0 || id > kMaxServoId) s.fail("id", "must be a servo ID in [0, 252]");
  wheel.id = static_cast<std::uint8_t>(id);
  s.read("joint", wheel.joint);
  s.read("reverse", wheel.reverse);
  s.finish();
}

}  // namespace

BridgeConfig load_bridge_config(const std::string& file) {
  BridgeConfig c;
  auto top = duo::config::load_section_file(file);
  auto s = top.section("bridge");
  s.read("port", c.port);
  s.read("baud", c.baud);
  s.read("low_latency", c.low_latency);
  s.read("cycle_rate", c.cycle_rate);
  s.read("odom_rate", c.odom_rate);
  s.read("status_rate", c.status_rate);
  s.read("command_timeout", c.command_timeout);
  s.read("reply_margin", c.reply_margin);
  s.read("max_missed_cycles", c.max_missed_cycles);
  s.read("reconnect_backoff_min", c.reconnect_backoff_min);
  s.read("reconnect_backoff_max", c.reconnect_backoff_max);
  s.read("reboot_on_hardware_error", c.reboot_on_hardware_error);
  s.read("max_reboots", c.max_reboots);
  s.read("health_period", c.health_period);
  s.read("realtime_priority", c.realtime_priority);
  auto servos = s.section("servos");
  servos.read("torque_constant", c.driver.torque_constant);
  servos.read("max_current", c.driver.max_current);
  servos.read("bus_watchdog", c.driver.bus_watchdog);
  int model = c.driver.model_number;
  servos.read("model_number", model);
  c.driver.model_number = static_cast<std::uint16_t>(model);
  servos.read("init_retries", c.driver.init_retries);
  auto left = servos.section("left");
  read_wheel(left, c.driver.wheels[0]);
  auto right = servos.section("right");
  read_wheel(right, c.driver.wheels[1]);
  servos.finish();
  auto odom = s.section("odometry");
  odom.read("wheel_radius", c.odometry.wheel_radius);
  odom.read("wheel_separation", c.odometry.wheel_separation);
  odom.finish();
  s.finish();
  top.finish();
  return c;
}

}  // namespace duo::hardware_bridge
