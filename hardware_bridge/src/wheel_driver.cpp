#include "duo/hardware_bridge/wheel_driver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "duo/common/log.hpp"

namespace duo::hardware_bridge {

namespace x = xm430;

namespace {

// Present Current (2) + Present Velocity (4) + Present Position (4): addresses 126..135.
constexpr std::uint16_t kStateAddress = x::kPresentCurrent;
constexpr std::uint16_t kStateLength = 10;
// Phase 0 of the health read: Hardware Error Status (70) up to Bus Watchdog (98).
constexpr std::uint16_t kHealthAddress0 = x::kHardwareErrorStatus;
constexpr std::uint16_t kHealthLength0 = x::kBusWatchdog - x::kHardwareErrorStatus + 1;
// Phase 1: Present Input Voltage (144, 2) and Present Temperature (146, 1).
constexpr std::uint16_t kHealthAddress1 = x::kPresentInputVoltage;
constexpr std::uint16_t kHealthLength1 = 3;

constexpr std::size_t kStatusOverhead = 11;  // header 7 + INST + ERR + CRC 2
// Start-up and maintenance exchanges are not time-critical: wait at least this long, so a
// loaded machine's late reply is not taken for a missing servo.
constexpr std::chrono::milliseconds kSetupWait{20};

}  // namespace

WheelDriver::WheelDriver(DynamixelBus& bus, WheelDriverConfig config)
    : bus_(bus), config_(std::move(config)) {
  duo::config::validate(config_, "wheel driver");
}

std::string WheelDriver::where(const WheelConfig& wheel) const {
  return "servo ID " + std::to_string(wheel.id) + " (" + wheel.joint + ") on " +
         bus_.port().path() + " at " + std::to_string(bus_.port().baud()) + " baud";
}

std::optional<Status> WheelDriver::transact_retry(const Bytes& packet, const WheelConfig& wheel,
                                                  std::size_t reply_data) {
  for (int attempt = 0; attempt <= config_.servos.init_retries; ++attempt) {
    if (auto status = bus_.transact(packet, wheel.id, reply_data, kSetupWait)) return status;
  }
  return std::nullopt;
}

void WheelDriver::ping(const WheelConfig& wheel) {
  const auto status = transact_retry(make_ping(wheel.id), wheel, 3);
  if (!status) {
    throw DriverError(
        "no reply from " + where(wheel) + ": check the servo's ID, its baud rate and its power",
        wheel.id);
  }
  if (status->data.size() != 3) {
    throw DriverError(where(wheel) + " answered a ping with " +
                          std::to_string(status->data.size()) + " bytes instead of 3",
                      wheel.id);
  }
  const auto model = static_cast<std::uint16_t>(le_value(std::span(status->data).subspan(0, 2)));
  if (model != config_.model_number) {
    throw DriverError(where(wheel) + " is model " + std::to_string(model) + ", expected " +
                          std::to_string(config_.model_number) + " (XM430-W210)",
                      wheel.id);
  }
  // Fast Sync Read support is not inferred from the firmware number: the first cycle asks,
  // and a servo without it answers an instruction error (then Sync Read is used).
  duo::log::get("bridge")->debug("{}: model {}, firmware {}", where(wheel), model, status->data[2]);
}

void WheelDriver::write_checked(const WheelConfig& wheel, std::uint16_t address,
                                std::uint32_t value, std::size_t size, const char* what) {
  const auto status =
      transact_retry(make_write(wheel.id, address, le_bytes(value, size)), wheel, 0);
  if (!status) throw DriverError("no reply from " + where(wheel) + " to writing " + what, wheel.id);
  if (!status->error.ok()) {
    throw DriverError("writing " + std::string(what) + " (address " + std::to_string(address) +
                          ") on " + where(wheel) + " failed: " + to_string(status->error.code) +
                          (status->error.alert ? " (hardware alert)" : ""),
                      wheel.id);
  }
}

std::int32_t WheelDriver::read_checked(const WheelConfig& wheel, std::uint16_t address,
                                       std::size_t size, const char* what) {
  const auto status =
      transact_retry(make_read(wheel.id, address, static_cast<std::uint16_t>(size)), wheel, size);
  if (!status) throw DriverError("no reply from " + where(wheel) + " to reading " + what, wheel.id);
  if (!status->error.ok() || status->data.size() != size) {
    throw DriverError("reading " + std::string(what) + " on " + where(wheel) +
                          " failed: " + to_string(status->error.code),
                      wheel.id);
  }
  return le_signed(status->data);
}

void WheelDriver::initialize() {
  fast_sync_ = true;
  for (const auto& w : config_.wheels) ping(w);
  for (const auto& w : config_.wheels) {
    write_checked(w, x::kTorqueEnable, 0, 1, "Torque Enable = 0");
    const auto error = static_cast<std::uint8_t>(
        read_checked(w, x::kHardwareErrorStatus, 1, "Hardware Error Status"));
    if (error != 0) {
      throw DriverError(where(w) + " is in hardware error: " + x::describe_hardware_error(error) +
                            " (only a Reboot clears it)",
                        w.id, error);
    }
  }
  std::int32_t servo_limit = 1193;
  for (const auto& w : config_.wheels) {
    // A tripped Bus Watchdog refuses goal writes until cleared: clear it first.
    write_checked(w, x::kBusWatchdog, 0, 1, "Bus Watchdog = 0 (clear a trip)");
    // EEPROM (torque off): current control, the mounting direction, no reply delay.
    write_checked(w, x::kOperatingMode, x::kCurrentControlMode, 1, "Operating Mode = 0 (current)");
    write_checked(w, x::kDriveMode, w.reverse ? 1 : 0, 1, "Drive Mode");
    write_checked(w, x::kReturnDelayTime, 0, 1, "Return Delay Time = 0");
    servo_limit = std::min(servo_limit, read_checked(w, x::kCurrentLimit, 2, "Current Limit"));
  }
  const auto ours = static_cast<std::int32_t>(std::floor(config_.max_current / x::kCurrentUnitA));
  limit_units_ = static_cast<std::int16_t>(std::clamp(std::min(servo_limit, ours), 0, 1193));
  const auto watchdog =
      static_cast<std::uint32_t>(std::lround(config_.servos.bus_watchdog / x::kBusWatchdogUnitS));
  for (const auto& w : config_.wheels) {
    // The mode change set Goal Current to Current Limit: zero it before torque on.
    write_checked(w, x::kGoalCurrent, 0, 2, "Goal Current = 0");
    write_checked(w, x::kBusWatchdog, watchdog, 1, "Bus Watchdog");
    write_checked(w, x::kTorqueEnable, 1, 1, "Torque Enable = 1");
  }
  // The position counter may have restarted (a reboot): unwrap from the new value onwards,
  // keeping the accumulated angle continuous.
  last_raw_ = {};
  health_ = {};
  duo::log::get("bridge")->info(
      "wheels {} and {} on {} ready: current control, limit {:.3f} A ({:.2f} N·m), bus watchdog "
      "{} ms, {}",
      config_.wheels[0].id, config_.wheels[1].id, bus_.port().path(),
      limit_units_ * x::kCurrentUnitA, torque_of_units(limit_units_), watchdog * 20,
      "fast sync read unless a servo refuses it");
}

std::int16_t WheelDriver::current_units(double torque) const {
  if (!std::isfinite(torque)) return 0;
  const double units = torque / config_.torque_constant / x::kCurrentUnitA;
  const double clamped = std::clamp(units, -double(limit_units_), double(limit_units_));
  return static_cast<std::int16_t>(std::lround(clamped));
}

double WheelDriver::torque_of_units(std::int32_t units) const {
  return units * x::kCurrentUnitA * config_.torque_constant;
}

void WheelDriver::sync_write_current(std::int16_t left, std::int16_t right, std::size_t& bytes) {
  const SyncWriteItem items[] = {
      {config_.wheels[0].id, le_bytes(static_cast<std::uint16_t>(left), 2)},
      {config_.wheels[1].id, le_bytes(static_cast<std::uint16_t>(right), 2)}};
  const Bytes packet = make_sync_write(x::kGoalCurrent, 2, items);
  bus_.send(packet);
  bytes += packet.size();
}

void WheelDriver::command_zero() {
  std::size_t bytes = 0;
  sync_write_current(0, 0, bytes);
}

void WheelDriver::release() {
  command_zero();
  const SyncWriteItem items[] = {{config_.wheels[0].id, {0}}, {config_.wheels[1].id, {0}}};
  bus_.send(make_sync_write(x::kTorqueEnable, 1, items));
}

bool WheelDriver::read_state(std::array<Bytes, 2>& data, std::array<StatusError, 2>& errors,
                             std::size_t& bytes,
                             std::optional<std::chrono::steady_clock::time_point> latest) {
  auto cap = [&](std::chrono::steady_clock::time_point t) {
    return latest ? std::min(t, *latest) : t;
  };
  const std::uint8_t ids[] = {config_.wheels[0].id, config_.wheels[1].id};
  if (fast_sync_) {
    const Bytes packet = make_fast_sync_read(kStateAddress, kStateLength, ids);
    bus_.send(packet);
    bytes += packet.size();
    const std::size_t reply = kHeaderSize + 1 + 2 * (kStateLength + 4u) + 0;
    const auto deadline =
        cap(std::chrono::steady_clock::now() + bus_.reply_timeout(packet.size(), reply));
    while (auto p = bus_.receive(deadline)) {
      if (p->id == kBroadcastId && p->instruction == Instruction::kStatus) {
        const auto entries = decode_fast_sync_status(*p, kStateLength);
        if (!entries || entries->size() != 2 || (*entries)[0].id != ids[0] ||
            (*entries)[1].id != ids[1]) {
          continue;  // not the reply to this question
        }
        bytes += p->wire.size();
        for (std::size_t i = 0; i < 2; ++i) {
          data[i] = (*entries)[i].data;
          errors[i] = (*entries)[i].error;
        }
        return true;
      }
      const auto status = decode_status(*p);
      if (status && status->error.code == ErrorCode::kInstruction &&
          (status->id == ids[0] || status->id == ids[1])) {
        duo::log::get("bridge")->warn(
            "servo ID {} on {} does not know Fast Sync Read (firmware below 45): falling back "
            "to Sync Read",
            status->id, bus_.port().path());
        fast_sync_ = false;
        bus_.flush();
        break;
      }
    }
    if (fast_sync_) {
      bus_.count_timeout();
      bus_.flush();
      return false;
    }
  }
  const Bytes packet = make_sync_read(kStateAddress, kStateLength, ids);
  bus_.send(packet);
  bytes += packet.size();
  const auto deadline =
      cap(std::chrono::steady_clock::now() +
          bus_.reply_timeout(packet.size(), 2 * (kStatusOverhead + kStateLength)));
  std::array<bool, 2> got{false, false};
  while (!(got[0] && got[1])) {
    const auto p = bus_.receive(deadline);
    if (!p) {
      bus_.count_timeout();
      bus_.flush();
      return false;
    }
    const auto status = decode_status(*p);
    if (!status || status->data.size() != kStateLength) continue;
    for (std::size_t i = 0; i < 2; ++i) {
      if (status->id == ids[i]) {
        data[i] = status->data;
        errors[i] = status->error;
        got[i] = true;
        bytes += p->wire.size();
      }
    }
  }
  return true;
}

CycleResult WheelDriver::cycle(double left_torque, double right_torque,
                               std::optional<std::chrono::steady_clock::time_point> latest) {
  CycleResult result;
  // A reply that came after its cycle gave up on it must not pass for this cycle's answer.
  bus_.flush();
  sync_write_current(current_units(left_torque), current_units(right_torque), result.bytes);
  std::array<Bytes, 2> data;
  std::array<StatusError, 2> errors;
  if (!read_state(data, errors, result.bytes, latest)) return result;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::span<const std::uint8_t> d(data[i]);
    auto& w = result.wheels[i];
    w.error = errors[i];
    result.alert = result.alert || errors[i].alert;
    const std::int32_t current = le_signed(d.subspan(0, 2));
    const std::int32_t velocity = le_signed(d.subspan(2, 4));
    const std::uint32_t raw = le_value(d.subspan(6, 4));
    // Unwrap: the difference of two 32-bit counts, taken modulo 2^32, is the true step as
    // long as the wheel turns less than half the counter's range between two reads.
    if (last_raw_[i]) {
      ticks_[i] += static_cast<std::int32_t>(raw - *last_raw_[i]);
    } else if (!started_[i]) {
      ticks_[i] = static_cast<std::int32_t>(raw);  // the angle starts where the servo is
      started_[i] = true;
    }
    last_raw_[i] = raw;
    w.angle = static_cast<double>(ticks_[i]) * 2 * std::numbers::pi / x::kPositionUnitsPerRev;
    w.velocity = velocity * x::kVelocityUnitRpm * 2 * std::numbers::pi / 60.0;
    w.current = current * x::kCurrentUnitA;
    w.torque = torque_of_units(current);
  }
  result.ok = true;
  return result;
}

void WheelDriver::read_health(int phase) {
  const std::uint8_t ids[] = {config_.wheels[0].id, config_.wheels[1].id};
  const std::uint16_t address = phase == 0 ? kHealthAddress0 : kHealthAddress1;
  const std::uint16_t length = phase == 0 ? kHealthLength0 : kHealthLength1;
  const Bytes packet = make_sync_read(address, length, ids);
  bus_.send(packet);
  const auto deadline = std::chrono::steady_clock::now() +
                        bus_.reply_timeout(packet.size(), 2 * (kStatusOverhead + length));
  for (int got = 0; got < 2;) {
    const auto p = bus_.receive(deadline);
    if (!p) {
      bus_.count_timeout();
      bus_.flush();
      return;
    }
    const auto status = decode_status(*p);
    if (!status || status->data.size() != length) continue;
    for (std::size_t i = 0; i < 2; ++i) {
      if (status->id != ids[i]) continue;
      auto& h = health_[i];
      if (phase == 0) {
        h.hardware_error = status->data[0];
        h.watchdog_tripped = status->data[length - 1] == x::kBusWatchdogTripped;
      } else {
        h.voltage = le_value(std::span(status->data).subspan(0, 2)) * x::kVoltageUnitV;
        h.temperature = status->data[2];
      }
      h.valid = true;
      ++got;
    }
  }
}

void WheelDriver::rearm_watchdog(std::size_t wheel) {
  const auto& w = config_.wheels.at(wheel);
  const auto units =
      static_cast<std::uint32_t>(std::lround(config_.servos.bus_watchdog / x::kBusWatchdogUnitS));
  write_checked(w, x::kBusWatchdog, 0, 1, "Bus Watchdog = 0 (clear a trip)");
  write_checked(w, x::kBusWatchdog, units, 1, "Bus Watchdog");
  health_[wheel].watchdog_tripped = false;
}

void WheelDriver::reboot(std::size_t wheel) {
  const auto& w = config_.wheels.at(wheel);
  const auto status = transact_retry(make_reboot(w.id), w, 0);
  if (!status) throw DriverError("no reply from " + where(w) + " to Reboot", w.id);
  health_[wheel] = {};
}

}  // namespace duo::hardware_bridge
