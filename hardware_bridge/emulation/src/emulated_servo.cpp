#include "duo/dynamixel_emulation/emulated_servo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace duo::hardware_bridge {

namespace x = xm430;

namespace {

constexpr std::uint8_t kValidOperatingModes[] = {0, 1, 3, 4, 5, 16};

bool is_goal_field(std::uint16_t address) {
  return address == x::kGoalCurrent || address == x::kGoalVelocity || address == x::kGoalPosition ||
         address == 100 /* Goal PWM */;
}

std::int64_t decode(const x::Field& f, std::span<const std::uint8_t> bytes) {
  const std::uint32_t raw = le_value(bytes);
  if (f.min >= 0) return raw;  // unsigned field
  return le_signed(bytes);
}

}  // namespace

EmulatedServo::EmulatedServo(EmulatedServoOptions options) : options_(options) {
  options_.motor.validate();
  for (const auto& f : x::fields()) put_locked(f.address, f.size, f.initial);
  put_locked(x::kId, 1, options_.id);
  put_locked(x::kFirmwareVersion, 1, options_.firmware_version);
  put_locked(x::kBaudRate, 1, options_.baud_code);
  put_locked(x::kModelNumber, 2, x::kModelXm430W210);
  put_locked(x::kPresentInputVoltage, 2, std::lround(options_.input_voltage / x::kVoltageUnitV));
  put_locked(x::kPresentTemperature, 1, std::lround(options_.temperature));
}

std::int64_t EmulatedServo::get_locked(std::uint16_t address, std::uint8_t size) const {
  return le_signed(std::span(table_.data() + address, size));
}

void EmulatedServo::put_locked(std::uint16_t address, std::uint8_t size, std::int64_t value) {
  const auto v = static_cast<std::uint32_t>(value);
  for (std::uint8_t i = 0; i < size; ++i)
    table_[address + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void EmulatedServo::reset_ram_locked() {
  for (const auto& f : x::fields()) {
    if (!f.eeprom && f.access == x::Access::kReadWrite) put_locked(f.address, f.size, f.initial);
  }
  table_[x::kHardwareErrorStatus] = 0;
  last_instruction_.reset();
}

std::uint8_t EmulatedServo::id() const {
  std::lock_guard lock(mutex_);
  return table_[x::kId];
}

bool EmulatedServo::torque_on_locked() const {
  const bool shutdown = (table_[x::kHardwareErrorStatus] & table_[x::kShutdown]) != 0;
  return table_[x::kTorqueEnable] == 1 && table_[x::kOperatingMode] == x::kCurrentControlMode &&
         table_[x::kBusWatchdog] != x::kBusWatchdogTripped && !shutdown;
}

double EmulatedServo::supply_locked() const {
  return static_cast<double>(get_locked(x::kPresentInputVoltage, 2)) * x::kVoltageUnitV *
         static_cast<double>(get_locked(x::kPwmLimit, 2)) / static_cast<double>(x::kFullPwm);
}

double EmulatedServo::current_locked() const {
  if (!torque_on_locked()) return 0.0;
  const auto limit = get_locked(x::kCurrentLimit, 2);
  const auto goal = std::clamp<std::int64_t>(get_locked(x::kGoalCurrent, 2), -limit, limit);
  const double sign = (table_[x::kDriveMode] & 0x01) ? -1.0 : 1.0;
  return options_.motor.current(sign * static_cast<double>(goal) * x::kCurrentUnitA,
                                shaft_.velocity, supply_locked());
}

void EmulatedServo::update_locked(Duration now) {
  const std::uint8_t watchdog = table_[x::kBusWatchdog];
  if (watchdog >= 1 && watchdog <= 127 && last_instruction_ &&
      now - *last_instruction_ >
          std::chrono::duration_cast<Duration>(watchdog * std::chrono::milliseconds(20))) {
    table_[x::kBusWatchdog] = x::kBusWatchdogTripped;
  }
  if (model_) shaft_ = model_->advance(applied_torque_, now);
  const double current = current_locked();
  applied_torque_ = current * options_.torque_constant;

  // Present values, in the frame the Drive Mode gives them.
  const double sign = (table_[x::kDriveMode] & 0x01) ? -1.0 : 1.0;
  put_locked(x::kPresentCurrent, 2, std::llround(sign * current / x::kCurrentUnitA));
  const double duty =
      torque_on_locked() ? options_.motor.duty(current, shaft_.velocity, supply_locked()) : 0.0;
  put_locked(x::kPresentPwm, 2, std::llround(sign * duty * static_cast<double>(x::kFullPwm)));
  const double rpm = sign * shaft_.velocity * 60.0 / (2 * std::numbers::pi);
  put_locked(x::kPresentVelocity, 4, std::llround(rpm / x::kVelocityUnitRpm));
  // Multi-turn position: a 32-bit counter that wraps, as the servo's does.
  const double turns = sign * shaft_.angle / (2 * std::numbers::pi);
  const long double ticks =
      std::floor(static_cast<long double>(turns) * x::kPositionUnitsPerRev + 0.5L) +
      get_locked(20, 4) /* Homing Offset */;
  const long double wrapped = std::fmod(ticks, 4294967296.0L);
  put_locked(x::kPresentPosition, 4,
             static_cast<std::int64_t>(wrapped < 0 ? wrapped + 4294967296.0L : wrapped));
  const auto moving = std::llabs(get_locked(x::kPresentVelocity, 4)) > get_locked(24, 4);
  table_[122] = moving ? 1 : 0;
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now).count();
  put_locked(120, 2, ms % 32768);
}

double EmulatedServo::output_torque(Duration now) {
  std::lock_guard lock(mutex_);
  update_locked(now);
  return applied_torque_;
}

void EmulatedServo::set_shaft_state(ShaftState state) {
  std::lock_guard lock(mutex_);
  shaft_ = state;
}

ShaftState EmulatedServo::shaft_state() const {
  std::lock_guard lock(mutex_);
  return shaft_;
}

void EmulatedServo::set_motor_model(std::unique_ptr<MotorModel> model) {
  std::lock_guard lock(mutex_);
  model_ = std::move(model);
}

void EmulatedServo::inject_hardware_error(std::uint8_t bits) {
  std::lock_guard lock(mutex_);
  table_[x::kHardwareErrorStatus] |= bits;
  if (bits & table_[x::kShutdown]) table_[x::kTorqueEnable] = 0;
}

void EmulatedServo::set_temperature(double celsius) {
  std::lock_guard lock(mutex_);
  put_locked(x::kPresentTemperature, 1, std::clamp<long>(std::lround(celsius), 0, 255));
}

void EmulatedServo::set_input_voltage(double volts) {
  std::lock_guard lock(mutex_);
  put_locked(x::kPresentInputVoltage, 2,
             std::clamp<long>(std::lround(volts / x::kVoltageUnitV), 0, 65535));
}

void EmulatedServo::set_responding(bool responding) {
  std::lock_guard lock(mutex_);
  responding_ = responding;
}

bool EmulatedServo::responding() const {
  std::lock_guard lock(mutex_);
  return responding_;
}

std::int32_t EmulatedServo::table_value(std::uint16_t address, std::uint8_t size) const {
  std::lock_guard lock(mutex_);
  if (address + size > x::kTableSize || size == 0 || size > 4) return 0;
  const auto* f = x::field_at(address);
  if (f && f->min >= 0 && f->size == size) {
    return static_cast<std::int32_t>(le_value(std::span(table_.data() + address, size)));
  }
  return static_cast<std::int32_t>(get_locked(address, size));
}

bool EmulatedServo::watchdog_tripped() const {
  std::lock_guard lock(mutex_);
  return table_[x::kBusWatchdog] == x::kBusWatchdogTripped;
}

std::uint8_t EmulatedServo::baud_code() const {
  std::lock_guard lock(mutex_);
  return table_[x::kBaudRate];
}

bool EmulatedServo::supports_fast_sync_read() const {
  std::lock_guard lock(mutex_);
  return table_[x::kFirmwareVersion] >= x::kFirstFastSyncFirmware;
}

void EmulatedServo::note_instruction(Duration now) {
  std::lock_guard lock(mutex_);
  update_locked(now);  // a gap that was too long trips before this packet counts
  last_instruction_ = now;
}

std::uint8_t EmulatedServo::status_return_level() const {
  std::lock_guard lock(mutex_);
  return table_[x::kStatusReturnLevel];
}

EmulatedServo::Duration EmulatedServo::return_delay() const {
  std::lock_guard lock(mutex_);
  return std::chrono::microseconds(2 * table_[x::kReturnDelayTime]);
}

StatusError EmulatedServo::status_error(ErrorCode code) const {
  std::lock_guard lock(mutex_);
  return {table_[x::kHardwareErrorStatus] != 0, code};
}

EmulatedServo::ReadResult EmulatedServo::read(std::uint16_t address, std::uint16_t length,
                                              Duration now) {
  std::lock_guard lock(mutex_);
  if (length == 0 || std::size_t{address} + length > x::kTableSize) {
    return {ErrorCode::kDataRange, {}};
  }
  update_locked(now);
  return {ErrorCode::kNone, Bytes(table_.begin() + address, table_.begin() + address + length)};
}

ErrorCode EmulatedServo::check_write_locked(std::uint16_t address,
                                            std::span<const std::uint8_t> data) const {
  if (data.empty()) return ErrorCode::kDataLength;
  const std::size_t end = std::size_t{address} + data.size();
  if (end > x::kTableSize) return ErrorCode::kDataRange;
  const bool torque_enabled = table_[x::kTorqueEnable] == 1;
  const bool tripped = table_[x::kBusWatchdog] == x::kBusWatchdogTripped;
  for (const auto& f : x::fields()) {
    const std::size_t f_end = std::size_t{f.address} + f.size;
    if (f_end <= address || f.address >= end) continue;                     // not touched
    if (f.address < address || f_end > end) return ErrorCode::kDataLength;  // partly covered
    if (f.access == x::Access::kRead) return ErrorCode::kAccess;
    if (f.eeprom && torque_enabled) return ErrorCode::kAccess;
    const std::int64_t v = decode(f, data.subspan(f.address - address, f.size));
    if (v < f.min || v > f.max) return ErrorCode::kDataRange;
    if (f.address == x::kOperatingMode &&
        std::find(std::begin(kValidOperatingModes), std::end(kValidOperatingModes), v) ==
            std::end(kValidOperatingModes)) {
      return ErrorCode::kDataRange;
    }
    // After a Bus Watchdog trip the servo refuses goals until address 98 is written 0.
    if (tripped && (is_goal_field(f.address) || (f.address == x::kBusWatchdog && v != 0))) {
      return ErrorCode::kDataRange;
    }
    if (f.address == x::kGoalCurrent && std::llabs(v) > get_locked(x::kCurrentLimit, 2)) {
      return ErrorCode::kDataLimit;
    }
    if (f.address == x::kTorqueEnable && v == 1 &&
        (table_[x::kHardwareErrorStatus] & table_[x::kShutdown]) != 0) {
      return ErrorCode::kResultFail;  // in shutdown: torque stays off until a Reboot
    }
  }
  return ErrorCode::kNone;
}

ErrorCode EmulatedServo::write(std::uint16_t address, std::span<const std::uint8_t> data,
                               Duration now) {
  std::lock_guard lock(mutex_);
  update_locked(now);
  const ErrorCode error = check_write_locked(address, data);
  if (error != ErrorCode::kNone) return error;
  for (const auto& f : x::fields()) {
    const std::size_t f_end = std::size_t{f.address} + f.size;
    if (f_end <= address || f.address >= address + data.size()) continue;
    std::copy_n(data.begin() + (f.address - address), f.size, table_.begin() + f.address);
    // A mode change resets Goal Current to Current Limit (e-manual, Operating Mode).
    if (f.address == x::kOperatingMode) {
      put_locked(x::kGoalCurrent, 2, get_locked(x::kCurrentLimit, 2));
    }
    // Arming the watchdog starts its interval now.
    if (f.address == x::kBusWatchdog) last_instruction_ = now;
  }
  update_locked(now);
  return ErrorCode::kNone;
}

void EmulatedServo::reboot(Duration now) {
  std::lock_guard lock(mutex_);
  reset_ram_locked();
  update_locked(now);
}

}  // namespace duo::hardware_bridge
