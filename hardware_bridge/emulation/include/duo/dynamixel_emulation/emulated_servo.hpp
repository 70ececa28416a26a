#pragma once
// One emulated XM430-W210-T: its control table (addresses, sizes, access, limits), the
// instructions of Protocol 2.0 as they concern one servo, the Status Return Level, the Bus
// Watchdog, Hardware Error injection and a current-controlled motor.
//
// Thread-safe: the bus thread handles packets while a simulator, at ~1 kHz on its own thread,
// reads output_torque() and sets the shaft state.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>

#include "duo/dynamixel_emulation/motor_model.hpp"
#include "duo/hardware_bridge/control_table.hpp"
#include "duo/hardware_bridge/protocol.hpp"

namespace duo::hardware_bridge {

struct EmulatedServoOptions {
  std::uint8_t id{1};
  std::uint8_t firmware_version{48};  // below 45: no Fast Sync Read (instruction error)
  //! Same default as the bridge's config, so torque in == torque out.
  double torque_constant{xm430::kTorqueConstantNmPerA};  // [N·m/A]
  //! The DC motor behind the current loop: how much of the goal its supply can drive.
  SpeedTorqueLine motor{};
  double input_voltage{12.0};  // [V]
  double temperature{30.0};    // [°C]
  std::uint8_t baud_code{3};   // Baud Rate (address 8): 1 Mbps
};

class EmulatedServo {
 public:
  using Duration = std::chrono::nanoseconds;

  explicit EmulatedServo(EmulatedServoOptions options);
  EmulatedServo(const EmulatedServo&) = delete;
  EmulatedServo& operator=(const EmulatedServo&) = delete;

  // --- for a simulator or a test (thread-safe) ------------------------------------------------

  //! The ID it answers to now (address 7).
  std::uint8_t id() const;
  //! The torque the motor produces now [N·m, servo frame]: Goal Current clamped to Current
  //! Limit, reversed by Drive Mode bit 0, then held to what the supply (Present Input Voltage
  //! times PWM Limit) drives at the shaft's speed (the motor's speed-torque line), times the
  //! torque constant; zero unless torque is enabled in current mode with no Bus Watchdog trip
  //! or shutdown error. `now` is the emulator clock (the Bus Watchdog is evaluated at that
  //! time). Present Current and Present PWM report that current and its duty cycle.
  double output_torque(Duration now);
  //! The shaft state to report as Present Position/Velocity (when no motor model is set).
  void set_shaft_state(ShaftState state);
  ShaftState shaft_state() const;
  //! Plugs a motor model in (or out, with nullptr): it then drives the shaft.
  void set_motor_model(std::unique_ptr<MotorModel> model);

  //! Sets Hardware Error Status bits (address 70). Bits that are in Shutdown (address 63)
  //! switch the torque off until a Reboot. Every status packet then carries the alert bit.
  void inject_hardware_error(std::uint8_t bits);
  void set_temperature(double celsius);
  void set_input_voltage(double volts);
  //! A servo that is powered off or unplugged from the bus: it answers nothing.
  void set_responding(bool responding);
  bool responding() const;

  //! Raw control-table access for tests (no access checks); signed as the field is.
  std::int32_t table_value(std::uint16_t address, std::uint8_t size) const;
  bool watchdog_tripped() const;
  std::uint8_t baud_code() const;
  bool supports_fast_sync_read() const;

  // --- for the bus -----------------------------------------------------------------------------

  //! Counts a packet addressed to it (own ID or broadcast) for the Bus Watchdog, after first
  //! evaluating the watchdog at `now`.
  void note_instruction(Duration now);
  //! Status Return Level (address 68).
  std::uint8_t status_return_level() const;
  //! Return Delay Time (address 9) as a duration.
  Duration return_delay() const;
  //! The error byte of its status packets (alert bit from Hardware Error Status).
  StatusError status_error(ErrorCode code = ErrorCode::kNone) const;

  //! Data of a read (with the present values refreshed at `now`), or the error code.
  struct ReadResult {
    ErrorCode error{ErrorCode::kNone};
    Bytes data;
  };
  ReadResult read(std::uint16_t address, std::uint16_t length, Duration now);
  //! Applies a write (all or nothing); the error code of its status packet.
  ErrorCode write(std::uint16_t address, std::span<const std::uint8_t> data, Duration now);
  //! Reboot: RAM back to defaults, Hardware Error Status cleared, torque off.
  void reboot(Duration now);

 private:
  void update_locked(Duration now);  // watchdog + motor model + present values
  double current_locked() const;     // [A, servo frame] what flows now (0 with torque off)
  double supply_locked() const;      // [V] at the motor: Present Input Voltage x PWM Limit
  bool torque_on_locked() const;
  std::int64_t get_locked(std::uint16_t address, std::uint8_t size) const;
  void put_locked(std::uint16_t address, std::uint8_t size, std::int64_t value);
  void reset_ram_locked();
  ErrorCode check_write_locked(std::uint16_t address, std::span<const std::uint8_t> data) const;

  EmulatedServoOptions options_;
  mutable std::mutex mutex_;
  std::array<std::uint8_t, xm430::kTableSize> table_{};
  ShaftState shaft_;
  std::unique_ptr<MotorModel> model_;
  std::optional<Duration> last_instruction_;
  bool responding_{true};
  double applied_torque_{0};  // the torque since the last update (for the motor model)
};

}  // namespace duo::hardware_bridge
