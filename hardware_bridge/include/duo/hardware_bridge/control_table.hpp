#pragma once
// The XM430-W210-T control table (firmware 45+), as data: address, size, access, area, default
// and limits, from the ROBOTIS e-manual (emanual.robotis.com/docs/en/dxl/x/xm430-w210/).
// The driver uses the addresses; the emulator enforces the sizes, access and limits.

#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace duo::hardware_bridge::xm430 {

enum class Access : std::uint8_t { kRead, kReadWrite };

struct Field {
  std::string_view name;
  std::uint16_t address;
  std::uint8_t size;  // bytes
  Access access;
  bool eeprom;           // below 64: writable only with torque off
  std::int64_t initial;  // factory default (as a signed value)
  std::int64_t min;      // write range (static; Goal Current is also held to Current Limit)
  std::int64_t max;
};

//! Every field, in address order.
std::span<const Field> fields();
//! The field starting exactly at `address`, if any.
const Field* field_at(std::uint16_t address);

// Addresses the bridge uses.
inline constexpr std::uint16_t kModelNumber = 0;
inline constexpr std::uint16_t kFirmwareVersion = 6;
inline constexpr std::uint16_t kId = 7;
inline constexpr std::uint16_t kBaudRate = 8;
inline constexpr std::uint16_t kReturnDelayTime = 9;
inline constexpr std::uint16_t kDriveMode = 10;
inline constexpr std::uint16_t kOperatingMode = 11;
inline constexpr std::uint16_t kPwmLimit = 36;
inline constexpr std::uint16_t kCurrentLimit = 38;
inline constexpr std::uint16_t kShutdown = 63;
inline constexpr std::uint16_t kTorqueEnable = 64;
inline constexpr std::uint16_t kLed = 65;
inline constexpr std::uint16_t kStatusReturnLevel = 68;
inline constexpr std::uint16_t kHardwareErrorStatus = 70;
inline constexpr std::uint16_t kBusWatchdog = 98;
inline constexpr std::uint16_t kGoalCurrent = 102;
inline constexpr std::uint16_t kGoalVelocity = 104;
inline constexpr std::uint16_t kGoalPosition = 116;
inline constexpr std::uint16_t kPresentPwm = 124;
inline constexpr std::uint16_t kPresentCurrent = 126;
inline constexpr std::uint16_t kPresentVelocity = 128;
inline constexpr std::uint16_t kPresentPosition = 132;
inline constexpr std::uint16_t kPresentInputVoltage = 144;
inline constexpr std::uint16_t kPresentTemperature = 146;
//! Size of the RAM image the emulator keeps (the table ends at 661 with the indirect data).
inline constexpr std::uint16_t kTableSize = 662;

inline constexpr std::uint16_t kModelXm430W210 = 1030;
//! Fast Sync Read arrived in firmware 45.
inline constexpr std::uint8_t kFirstFastSyncFirmware = 45;

// Operating modes (address 11).
inline constexpr std::uint8_t kCurrentControlMode = 0;
inline constexpr std::uint8_t kVelocityControlMode = 1;
inline constexpr std::uint8_t kPositionControlMode = 3;

// Hardware Error Status bits (address 70).
inline constexpr std::uint8_t kInputVoltageError = 0x01;
inline constexpr std::uint8_t kOverheatingError = 0x04;
inline constexpr std::uint8_t kMotorEncoderError = 0x08;
inline constexpr std::uint8_t kElectricalShockError = 0x10;
inline constexpr std::uint8_t kOverloadError = 0x20;

//! The bus watchdog byte after a trip (-1).
inline constexpr std::uint8_t kBusWatchdogTripped = 0xFF;

// Units of the control table.
inline constexpr double kCurrentUnitA = 0.00269;        // Goal/Present Current [A/unit]
inline constexpr double kVelocityUnitRpm = 0.229;       // Present Velocity [rev/min/unit]
inline constexpr double kPositionUnitsPerRev = 4096.0;  // Present Position [units/rev]
inline constexpr double kVoltageUnitV = 0.1;            // Present Input Voltage [V/unit]
inline constexpr double kBusWatchdogUnitS = 0.020;      // Bus Watchdog [s/unit]
inline constexpr double kReturnDelayUnitS = 2e-6;       // Return Delay Time [s/unit]

//! Baud Rate (address 8) value for a bit rate, or nullopt when the XM430 has none.
std::optional<std::uint8_t> baud_rate_code(int baud);
//! The bit rate of a Baud Rate value, or nullopt.
std::optional<int> baud_from_code(std::uint8_t code);

//! Names the set bits of Hardware Error Status ("overload, overheating").
std::string describe_hardware_error(std::uint8_t bits);

}  // namespace duo::hardware_bridge::xm430

namespace duo::hardware_bridge::xm430 {

//! Torque constant of the XM430-W210 [N·m/A]: stall torque 3.0 N·m at stall current 2.3 A
//! (12 V, e-manual specifications). The bridge's default and the emulator's model share it,
//! so a commanded torque comes back out of the emulator unchanged.
inline constexpr double kStallTorqueNm = 3.0;
inline constexpr double kStallCurrentA = 2.3;
inline constexpr double kTorqueConstantNmPerA = kStallTorqueNm / kStallCurrentA;
//! No-load speed of the XM430-W210 at 12 V (e-Manual): with the stall point, the two ends of
//! its speed-torque line at full PWM. 77 rev/min on a 33 mm wheel is the TurtleBot3 Waffle
//! Pi's 0.26 m/s top speed.
inline constexpr double kNoLoadSpeedRpm = 77.0;
inline constexpr double kNoLoadSpeedRadPerS = kNoLoadSpeedRpm * 2 * std::numbers::pi / 60;
inline constexpr double kRatedVoltageV = 12.0;
//! PWM Limit and Goal/Present PWM at 100 % duty.
inline constexpr std::int64_t kFullPwm = 885;

}  // namespace duo::hardware_bridge::xm430
