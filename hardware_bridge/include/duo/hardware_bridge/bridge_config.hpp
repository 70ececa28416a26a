#pragma once
// What the hardware bridge itself can be told (`bridge:` in deploy/config/duo-bridge.yaml):
// the port, the rates, the timeouts and the fault policy. The robot's numbers (wheel radius
// and separation, servo IDs, joints, torque constant, current limit) are not here: they come
// from duo::RobotDescription, and driver_config()/odometry_config() join the two.

#include <string>

#include "duo/common/config/fields.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/hardware_bridge/serial_port.hpp"
#include "duo/hardware_bridge/wheel_driver.hpp"
#include "duo/hardware_bridge/wheel_odometry.hpp"

namespace duo::hardware_bridge {

struct BridgeConfig {
  //! left | right, the topic namespace /duo/<robot>. Set from --robot, not read from a file:
  //! one file serves both robots.
  std::string robot{"left"};
  std::string port{"/dev/ttyUSB0"};
  int baud{1'000'000};
  bool low_latency{true};
  double cycle_rate{500};             // [Hz]: joint_states and the bus exchange
  double odom_rate{100};              // [Hz]
  double status_rate{10};             // [Hz]
  double command_timeout{0.050};      // [s] without a fresh wheel_torque -> zero current
  double reply_margin{0.0015};        // [s] added to the wire time of each exchange
  int max_missed_cycles{25};          // unanswered cycles in a row before the port is reopened
  double reconnect_backoff_min{0.1};  // [s]
  double reconnect_backoff_max{2.0};  // [s]
  bool reboot_on_hardware_error{true};
  int max_reboots{3};         // per servo over the bridge's life; then stay in fault
  double health_period{0.1};  // [s] Hardware Error Status, watchdog, voltage, temperature
  int realtime_priority{40};  // SCHED_FIFO priority of the cycle thread; 0: normal
  ServoSettings servos;       // Bus Watchdog, start-up retries

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("port", port, "", Rule::non_empty(), "serial device of the Dynamixel bus");
    a.field("baud", baud, "", {}, "bus bit rate (the TurtleBot3's is 1000000)");
    a.field("low_latency", low_latency, "", {},
            "ASYNC_LOW_LATENCY and the FTDI latency timer at 1 ms");
    a.field("cycle_rate", cycle_rate, "Hz", Rule::in(10, 2000), "bus exchange and joint_states");
    a.field("odom_rate", odom_rate, "Hz", Rule::positive(), "odom");
    a.field("status_rate", status_rate, "Hz", Rule::positive(), "bridge_status");
    a.field("command_timeout", command_timeout, "s", Rule::above_up_to(0, 1),
            "without a fresh wheel_torque -> zero current");
    a.field("reply_margin", reply_margin, "s", Rule::in(0, 0.1),
            "added to each exchange's wire time (USB latency)");
    a.field("max_missed_cycles", max_missed_cycles, "", Rule::in(1, 10000),
            "unanswered cycles in a row before the port is reopened");
    a.field("reconnect_backoff_min", reconnect_backoff_min, "s", Rule::above_up_to(0, 60),
            "first wait before reopening the port or re-initialising");
    a.field("reconnect_backoff_max", reconnect_backoff_max, "s", Rule::above_up_to(0, 60),
            "the wait doubles up to this");
    a.field("reboot_on_hardware_error", reboot_on_hardware_error, "", {},
            "reboot a servo in hardware error (else stay in fault)");
    a.field("max_reboots", max_reboots, "", Rule::in(0, 1000),
            "per servo, then stay in fault (wheels off) for a human");
    a.field("health_period", health_period, "s", Rule::above_up_to(0, 60),
            "hardware error, bus watchdog, voltage, temperature");
    a.field("realtime_priority", realtime_priority, "", Rule::in(0, 99),
            "SCHED_FIFO priority of the cycle thread (0: normal scheduling)");
    a.section("servos", servos, "what the bridge sets on the servos");
    a.check(is_standard_baud(baud), "baud",
            "must be a standard rate between 9600 and 4000000, got " + std::to_string(baud));
    a.check(odom_rate <= cycle_rate, "odom_rate", "must be at most cycle_rate");
    a.check(status_rate <= cycle_rate, "status_rate", "must be at most cycle_rate");
    // The bridge's own zeroing must act before the servos' watchdog, which needs a re-arm.
    a.check(command_timeout < servos.bus_watchdog, "command_timeout",
            "must be shorter than servos.bus_watchdog (" +
                duo::config::format_number(servos.bus_watchdog) + " s)");
    a.check(reconnect_backoff_min <= reconnect_backoff_max, "reconnect_backoff_max",
            "must be at least reconnect_backoff_min");
  }
};

//! Reads the `bridge:` section of a YAML file (unknown keys refused, with a suggestion); an
//! empty path gives the defaults. Throws duo::config::ConfigError naming the file and key.
BridgeConfig load_bridge_config(const std::string& file);

//! The driver's configuration: the servos of `robot` with the bridge's servo settings. The
//! robot is checked against what the XM430 driver accepts (e.g. its Current Limit range);
//! a refusal names `where` (the description's file) and the key under `robot`.
WheelDriverConfig driver_config(const BridgeConfig& bridge, const RobotDescription& robot,
                                const std::string& where = "robot description");
//! The odometry's configuration: the wheel radius and separation of `robot`.
OdometryConfig odometry_config(const RobotDescription& robot);

}  // namespace duo::hardware_bridge
