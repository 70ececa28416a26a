#pragma once
// Everything the hardware bridge can be told, with the defaults of deploy/config/duo-bridge.yaml.

#include <string>

#include "duo/hardware_bridge/wheel_driver.hpp"
#include "duo/hardware_bridge/wheel_odometry.hpp"

namespace duo::hardware_bridge {

struct BridgeConfig {
  std::string robot{"left"};         // left | right (the topic namespace /duo/<robot>)
  std::string port{"/dev/ttyUSB0"};
  int baud{1'000'000};
  bool low_latency{true};
  WheelDriverConfig driver;
  OdometryConfig odometry;
  double cycle_rate{500};            // [Hz]: joint_states and the bus exchange
  double odom_rate{100};             // [Hz]
  double status_rate{10};            // [Hz]
  double command_timeout{0.050};     // [s] without a fresh wheel_torque -> zero current
  double reply_margin{0.0015};       // [s] added to the wire time of each exchange
  int max_missed_cycles{25};         // unanswered cycles in a row before the port is reopened
  double reconnect_backoff_min{0.1};  // [s]
  double reconnect_backoff_max{2.0};  // [s]
  bool reboot_on_hardware_error{true};
  int max_reboots{3};                // per servo over the bridge's life; then stay in fault
  double health_period{0.1};         // [s] Hardware Error Status, watchdog, voltage, temperature
  int realtime_priority{40};         // SCHED_FIFO priority of the cycle thread; 0: normal

  //! Throws std::invalid_argument naming the key and what is wrong.
  void validate() const;
};

//! Reads the `bridge:` section of a YAML file (strict: unknown keys are errors); an empty path
//! gives the defaults. Throws duo::config::ConfigError or std::invalid_argument.
BridgeConfig load_bridge_config(const std::string& file);

}  // namespace duo::hardware_bridge
