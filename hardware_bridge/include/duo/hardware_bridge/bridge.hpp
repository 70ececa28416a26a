#pragma once
// The hardware bridge without DDS: the 500 Hz cycle with its safety policy.
//
// Lifecycle, per step(now) on the loop thread:
//   disconnected -> (open the port, initialise the wheels) -> running | stopped
//   running: zero current when no fresh command for command_timeout or a stop is engaged
//            (the latched /duo/stop of docs/control.md: engaged until a newer release);
//            Hardware Error Status / Bus Watchdog / voltage / temperature every health_period;
//            a servo in hardware error is rebooted and re-initialised (up to max_reboots);
//   any serial failure -> disconnected, retried with exponential backoff; never exits.
// command() and stop() may be called from any thread (DDS callbacks).

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "duo/common/stop_latch.hpp"
#include "duo/hardware_bridge/bridge_config.hpp"
#include "duo/hardware_bridge/bridge_state.hpp"
#include "duo/hardware_bridge/dynamixel_bus.hpp"
#include "duo/hardware_bridge/wheel_driver.hpp"
#include "duo/hardware_bridge/wheel_odometry.hpp"

namespace duo::hardware_bridge {

//! What one step measured (when the wheels answered).
struct BridgeSample {
  std::array<WheelSample, 2> wheels;
  OdometryState odometry;
};

struct BridgeCounters {
  std::uint64_t bus_errors{0};            // timeouts and CRC errors since start (all connections)
  std::uint64_t retries{0};               // connection / initialisation attempts after the first
  std::uint64_t watchdog_trips{0};        // command timeouts that zeroed the wheels
  std::uint64_t reconnects{0};            // successful re-initialisations after a loss
  std::uint64_t servo_watchdog_trips{0};  // the servos' Bus Watchdog tripped (re-armed)
  std::uint64_t reboots{0};
};

struct BridgeStatusSnapshot {
  BridgeState state{BridgeState::kInitializing};
  std::string reason;
  BridgeCounters counters;
  bool stop_engaged{false};
  bool fast_sync_read{true};
  std::uint32_t bytes_per_cycle{0};
  std::array<ServoHealth, 2> servos{};
  std::array<bool, 2> alert{};
  std::array<double, 2> current{};  // [A], last Present Current
};

class Bridge {
 public:
  using Clock = std::chrono::steady_clock;

  //! Throws duo::config::ConfigError when the config or the robot breaks a rule.
  Bridge(BridgeConfig config, const RobotDescription& robot);
  //! With the built-in robot description (the TurtleBot3 Waffle Pi).
  explicit Bridge(BridgeConfig config);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  //! A torque command [N·m, + forward] received at `received`. Non-finite values are refused
  //! (returns false) and do not refresh the command.
  bool command(double left, double right, Clock::time_point received);
  //! A /duo/stop command, applied to the bridge's latch (robot config.robot, relaying as
  //! "bridge-<robot>"). True when it engaged or released the stop: the caller then publishes
  //! stop_relay(). The next step() writes zero current.
  bool stop(const duo::common::StopCommand& command);
  //! The relay of the command that decided the stop's state (none before the first).
  std::optional<duo::common::StopCommand> stop_relay() const;
  //! Whether the last step() ran with the stop engaged (status().stop_engaged; loop thread):
  //! the program publishes bridge_status at once when it changes.
  bool stop_applied() const { return status_.stop_engaged; }

  //! One cycle. The sample when the wheels answered.
  std::optional<BridgeSample> step(Clock::time_point now);
  //! Zero current and torque off, then close the port (clean exit).
  void shutdown();

  BridgeStatusSnapshot status() const;
  const BridgeConfig& config() const { return config_; }
  //! The servos as driven: the robot description's with the bridge's servo settings.
  const WheelDriverConfig& driver_config() const { return driver_config_; }

 private:
  void try_connect(Clock::time_point now);
  void lose_connection(Clock::time_point now, const std::string& why);
  void init_failed(Clock::time_point now, const std::string& why, BridgeState state);
  void check_health(Clock::time_point now);
  void set_state(BridgeState state, const std::string& reason);

  BridgeConfig config_;
  WheelDriverConfig driver_config_;
  std::unique_ptr<DynamixelBus> bus_;
  std::unique_ptr<WheelDriver> driver_;
  bool initialized_{false};
  bool ever_initialized_{false};
  Clock::time_point next_attempt_{};
  Clock::duration backoff_;
  int missed_cycles_{0};
  Clock::time_point next_health_{};
  int health_phase_{0};
  std::array<std::uint8_t, 2> logged_error_{};
  std::array<int, 2> reboots_{};
  std::string last_failure_;
  std::uint64_t errors_before_{0};  // bus errors of connections already closed
  WheelOdometry odometry_;

  mutable std::mutex command_mutex_;
  double left_{0}, right_{0};
  std::optional<Clock::time_point> command_time_;
  bool command_fresh_{false};
  duo::common::StopLatch stop_latch_;

  BridgeStatusSnapshot status_;
};

}  // namespace duo::hardware_bridge
