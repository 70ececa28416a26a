#pragma once
// The two XM430-W210-T wheels of one robot in current (torque) control: the start-up
// sequence, torque <-> current, and the 500 Hz exchange (one Sync Write of Goal Current + one
// Fast Sync Read of Present Current/Velocity/Position, or Sync Read where the firmware lacks
// it), with the wheel angle unwrapped across the 32-bit position counter.

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "duo/common/config/fields.hpp"
#include "duo/hardware_bridge/control_table.hpp"
#include "duo/hardware_bridge/dynamixel_bus.hpp"
#include "duo/hardware_bridge/protocol.hpp"

namespace duo::hardware_bridge {

//! One wheel's servo. The values come from the robot description (driver_config() in
//! bridge_config.hpp); the keys are the description's, so a refusal names the right one.
struct WheelConfig {
  std::uint8_t id{0};
  std::string joint;
  bool reverse{false};  // Drive Mode bit 0: the mirrored (right) wheel, so + drives forward

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("servo_id", id, "", Rule::in(0, kMaxServoId), "Dynamixel ID on the bus");
    a.field("joint", joint, "", Rule::non_empty(), "name in joint_states");
    a.field("reverse", reverse, "", {}, "mounted mirrored: Drive Mode bit 0");
  }
};

//! What the bridge itself decides about the servos (not the robot's): `bridge.servos`.
struct ServoSettings {
  double bus_watchdog{0.1};  // [s], set in 20 ms units (1..127)
  int init_retries{2};       // retries of each start-up exchange on a timeout

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("bus_watchdog", bus_watchdog, "s", Rule::in(0.02, 2.54),  // 1..127 units of 20 ms
            "the servos stop by themselves this long after the bridge's last instruction");
    a.field("init_retries", init_retries, "", Rule::non_negative(),
            "retries of each start-up exchange on a timeout");
  }
};

//! The driver's whole configuration. Built in one place, driver_config(), from the robot
//! description and the bridge config: it holds no robot numbers of its own.
struct WheelDriverConfig {
  std::array<WheelConfig, 2> wheels{};
  double torque_constant{0};  // [N·m/A]
  //! The bridge never commands more than this [A]; also held to the servo's Current Limit.
  double max_current{0};
  std::uint16_t model_number{0};
  ServoSettings servos;

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.section("left", wheels[0], "the left wheel");
    a.section("right", wheels[1], "the right wheel");
    a.field("servo_model_number", model_number, "", {}, "Dynamixel model number expected");
    a.field("torque_constant", torque_constant, "N m/A", Rule::positive(),
            "wheel torque per ampere");
    // The XM430-W210's Current Limit range, 1193 units of 2.69 mA: the servo refuses more.
    a.field("max_current", max_current, "A", Rule::above_up_to(0, 3.20917),
            "most current the bridge commands");
    a.section("servos", servos, "the bridge's servo settings");
    a.check(wheels[0].id != wheels[1].id, "right.servo_id", "must differ from left.servo_id");
  }
};

//! A start-up or reinitialisation failure: what() names the port and the servo ID.
class DriverError : public std::runtime_error {
 public:
  DriverError(const std::string& what, std::uint8_t id, std::uint8_t hardware_error = 0)
      : std::runtime_error(what), id_(id), hardware_error_(hardware_error) {}
  std::uint8_t id() const { return id_; }
  //! Non-zero when the servo is in a hardware error (only a Reboot clears it).
  std::uint8_t hardware_error() const { return hardware_error_; }

 private:
  std::uint8_t id_;
  std::uint8_t hardware_error_;
};

struct WheelSample {
  double angle{0};     // [rad], unwrapped, + forward
  double velocity{0};  // [rad/s]
  double torque{0};    // [N·m], from Present Current
  double current{0};   // [A]
  StatusError error;   // of its share of the reply
};

struct CycleResult {
  bool ok{false};  // both wheels answered
  std::array<WheelSample, 2> wheels;
  bool alert{false};     // a servo's error byte had the alert bit
  std::size_t bytes{0};  // on the wire, both directions
};

struct ServoHealth {
  std::uint8_t hardware_error{0};  // address 70
  bool watchdog_tripped{false};    // address 98 reads -1
  double temperature{0};           // [°C]
  double voltage{0};               // [V]
  bool valid{false};
};

class WheelDriver {
 public:
  WheelDriver(DynamixelBus& bus, WheelDriverConfig config);

  //! Ping both; then per servo: torque off, check Hardware Error Status, clear the Bus
  //! Watchdog, Operating Mode 0, Drive Mode, Return Delay 0, read Current Limit; then Goal
  //! Current 0, Bus Watchdog set, torque on. Throws DriverError (SerialError when the port fails).
  void initialize();
  //! Torques [N·m] in, wheel states out: one Sync Write + one (Fast) Sync Read. The reply is
  //! awaited until its wire time plus margin, but never past `latest` (the end of the cycle's
  //! slot): a late reply is a missed cycle, not a late next cycle.
  CycleResult cycle(double left_torque, double right_torque,
                    std::optional<std::chrono::steady_clock::time_point> latest = std::nullopt);
  //! Goal Current 0 on both (one Sync Write, no reply).
  void command_zero();
  //! Goal Current 0 and Torque Enable 0 on both (Sync Writes, no reply): a clean shutdown.
  void release();
  //! Reads Hardware Error Status and Bus Watchdog (phase 0) or voltage and temperature
  //! (phase 1) of both servos: one Sync Read, so a cycle stays under 2 ms.
  void read_health(int phase);
  //! Re-arms a tripped Bus Watchdog (98 <- 0, then the period).
  void rearm_watchdog(std::size_t wheel);
  //! Reboots one servo (clears its Hardware Error Status); initialize() must follow.
  void reboot(std::size_t wheel);

  const std::array<ServoHealth, 2>& health() const { return health_; }
  bool fast_sync_read() const { return fast_sync_; }
  std::int16_t current_units(double torque) const;
  double torque_of_units(std::int32_t units) const;
  std::int16_t current_limit_units() const { return limit_units_; }
  const WheelDriverConfig& config() const { return config_; }

 private:
  void ping(const WheelConfig& wheel);
  void write_checked(const WheelConfig& wheel, std::uint16_t address, std::uint32_t value,
                     std::size_t size, const char* what);
  std::optional<Status> transact_retry(const Bytes& packet, const WheelConfig& wheel,
                                       std::size_t reply_data);
  std::int32_t read_checked(const WheelConfig& wheel, std::uint16_t address, std::size_t size,
                            const char* what);
  bool read_state(std::array<Bytes, 2>& data, std::array<StatusError, 2>& errors,
                  std::size_t& bytes, std::optional<std::chrono::steady_clock::time_point> latest);
  void sync_write_current(std::int16_t left, std::int16_t right, std::size_t& bytes);
  std::string where(const WheelConfig& wheel) const;

  DynamixelBus& bus_;
  WheelDriverConfig config_;
  bool fast_sync_{true};
  std::int16_t limit_units_{0};
  std::array<ServoHealth, 2> health_{};
  // Unwrapping: the last raw 32-bit position and the accumulated ticks.
  std::array<std::optional<std::uint32_t>, 2> last_raw_{};
  std::array<std::int64_t, 2> ticks_{};
  std::array<bool, 2> started_{false, false};
};

}  // namespace duo::hardware_bridge
