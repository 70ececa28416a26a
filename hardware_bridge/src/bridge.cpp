#include "duo/hardware_bridge/bridge.hpp"

#include <algorithm>
#include <cmath>

#include "duo/common/log.hpp"
#include "duo/hardware_bridge/control_table.hpp"

namespace duo::hardware_bridge {

namespace {
auto logger() { return duo::log::get("bridge"); }

// The bridge config is checked before anything is built from it (members in order).
BridgeConfig checked(BridgeConfig config) {
  duo::config::validate(config, "bridge config", "bridge");
  return config;
}

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}
}  // namespace

Bridge::Bridge(BridgeConfig config) : Bridge(std::move(config), RobotDescription{}) {}

Bridge::Bridge(BridgeConfig config, const RobotDescription& robot)
    : config_(checked(std::move(config))),
      driver_config_(hardware_bridge::driver_config(config_, robot)),
      backoff_(seconds(config_.reconnect_backoff_min)),
      odometry_(odometry_config(robot)),
      stop_latch_(config_.robot, "bridge-" + config_.robot) {}

Bridge::~Bridge() { shutdown(); }

bool Bridge::command(double left, double right, Clock::time_point received) {
  if (!std::isfinite(left) || !std::isfinite(right)) return false;
  std::lock_guard lock(command_mutex_);
  left_ = left;
  right_ = right;
  command_time_ = received;
  command_fresh_ = true;
  return true;
}

bool Bridge::stop(const duo::common::StopCommand& command) {
  std::lock_guard lock(command_mutex_);
  if (!stop_latch_.apply(command)) return false;
  const auto from = duo::common::origin(command);
  if (stop_latch_.engaged()) {
    logger()->warn("stop engaged by '{}': {} (wheels at zero until released)", from.who, from.why);
  } else {
    logger()->info("stop released by '{}': {}", from.who, from.why);
  }
  return true;
}

std::optional<duo::common::StopCommand> Bridge::stop_relay() const {
  std::lock_guard lock(command_mutex_);
  return stop_latch_.relay();
}

void Bridge::set_state(BridgeState state, const std::string& reason) {
  status_.state = state;
  status_.reason = reason;
}

void Bridge::init_failed(Clock::time_point now, const std::string& why, BridgeState state) {
  initialized_ = false;
  set_state(state, why);
  if (why != last_failure_) {
    logger()->error("{} (retrying every {:.1f} s at most)", why, config_.reconnect_backoff_max);
    last_failure_ = why;
  } else {
    logger()->debug("still failing: {}", why);
  }
  next_attempt_ = now + backoff_;
  backoff_ = std::min<Clock::duration>(backoff_ * 2, seconds(config_.reconnect_backoff_max));
}

void Bridge::lose_connection(Clock::time_point now, const std::string& why) {
  if (bus_) {
    const auto c = bus_->counters();
    errors_before_ += c.timeouts + c.crc_errors;
  }
  driver_.reset();
  bus_.reset();
  init_failed(now, why, BridgeState::kDisconnected);
}

void Bridge::try_connect(Clock::time_point now) {
  if (next_attempt_ != Clock::time_point{}) ++status_.counters.retries;
  set_state(BridgeState::kInitializing, "");
  try {
    if (!bus_) {
      auto port = std::make_unique<SerialPort>(config_.port, config_.baud, config_.low_latency);
      bus_ = std::make_unique<DynamixelBus>(
          std::move(port), std::chrono::duration_cast<std::chrono::microseconds>(
                               std::chrono::duration<double>(config_.reply_margin)));
      driver_ = std::make_unique<WheelDriver>(*bus_, driver_config_);
    }
    driver_->initialize();
  } catch (const SerialError& e) {
    lose_connection(now, e.what());
    return;
  } catch (const DriverError& e) {
    const auto& wheels = driver_config_.wheels;
    const std::size_t i = e.id() == wheels[1].id ? 1 : 0;
    if (e.hardware_error() != 0 && config_.reboot_on_hardware_error &&
        reboots_[i] < config_.max_reboots) {
      try {
        logger()->warn("{}: rebooting it ({} of {})", e.what(), reboots_[i] + 1,
                       config_.max_reboots);
        driver_->reboot(i);
        ++reboots_[i];
        ++status_.counters.reboots;
      } catch (const std::exception& reboot_error) {
        logger()->error("reboot failed: {}", reboot_error.what());
      }
    }
    init_failed(now, e.what(), BridgeState::kFault);
    return;
  }
  initialized_ = true;
  missed_cycles_ = 0;
  backoff_ = seconds(config_.reconnect_backoff_min);
  odometry_.rebaseline();
  next_health_ = now;
  health_phase_ = 0;
  logged_error_ = {};
  if (ever_initialized_) {
    ++status_.counters.reconnects;
    logger()->info("wheels on {} back after: {}", config_.port, last_failure_);
  }
  ever_initialized_ = true;
  last_failure_.clear();
  set_state(BridgeState::kRunning, "");
}

void Bridge::check_health(Clock::time_point now) {
  const int phase = health_phase_;
  health_phase_ ^= 1;
  driver_->read_health(phase);
  status_.servos = driver_->health();
  if (phase != 0) return;
  const auto& wheels = driver_config_.wheels;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& h = driver_->health()[i];
    if (!h.valid) continue;
    if (h.hardware_error != logged_error_[i]) {
      if (h.hardware_error != 0) {
        logger()->error("servo ID {} ({}) on {}: hardware error: {}", wheels[i].id, wheels[i].joint,
                        config_.port, xm430::describe_hardware_error(h.hardware_error));
      } else {
        logger()->info("servo ID {} ({}): hardware error cleared", wheels[i].id, wheels[i].joint);
      }
      logged_error_[i] = h.hardware_error;
    }
    if (h.hardware_error != 0) {
      const std::string what =
          "servo ID " + std::to_string(wheels[i].id) + " (" + wheels[i].joint +
          ") hardware error: " + xm430::describe_hardware_error(h.hardware_error);
      if (config_.reboot_on_hardware_error && reboots_[i] < config_.max_reboots) {
        logger()->warn("{}: rebooting it ({} of {}) and re-initialising", what, reboots_[i] + 1,
                       config_.max_reboots);
        driver_->reboot(i);
        ++reboots_[i];
        ++status_.counters.reboots;
        initialized_ = false;
        set_state(BridgeState::kFault, what + " (rebooting)");
        last_failure_ = what + " (rebooted)";
        // The servo needs a moment to boot before it answers again.
        next_attempt_ = now + seconds(config_.reconnect_backoff_min);
        return;
      }
      set_state(BridgeState::kFault,
                what + (config_.reboot_on_hardware_error ? " (reboot limit reached)"
                                                         : " (reboot disabled by the config)"));
    }
    if (h.watchdog_tripped) {
      ++status_.counters.servo_watchdog_trips;
      logger()->warn(
          "servo ID {} ({}): its Bus Watchdog tripped (the bus was quiet for over {} "
          "ms): re-arming it",
          wheels[i].id, wheels[i].joint, std::lround(config_.servos.bus_watchdog * 1000));
      driver_->rearm_watchdog(i);
    }
  }
}

std::optional<BridgeSample> Bridge::step(Clock::time_point now) {
  std::string stop_reason;
  {
    std::lock_guard lock(command_mutex_);
    status_.stop_engaged = stop_latch_.engaged();
    if (status_.stop_engaged) stop_reason = stop_latch_.reason();
  }
  if (!initialized_) {
    if (now < next_attempt_) return std::nullopt;
    try_connect(now);
    if (!initialized_) return std::nullopt;
  }

  double left = 0, right = 0;
  const bool stopped = status_.stop_engaged;
  {
    std::lock_guard lock(command_mutex_);
    const bool fresh = command_time_ && now - *command_time_ <= seconds(config_.command_timeout);
    if (fresh) {
      left = left_;
      right = right_;
    } else if (command_fresh_) {
      command_fresh_ = false;
      ++status_.counters.watchdog_trips;
      logger()->warn("no wheel_torque for {} ms: commanding zero current",
                     std::lround(config_.command_timeout * 1000));
    }
  }
  if (stopped || status_.state == BridgeState::kFault) left = right = 0;
  if (status_.state != BridgeState::kFault) {
    set_state(stopped ? BridgeState::kStopped : BridgeState::kRunning, stopped ? stop_reason : "");
  }

  try {
    // Leave a tenth of the slot for publishing, so a late reply never delays the next cycle.
    const auto slot_end = now + seconds(0.9 / config_.cycle_rate);
    const CycleResult result = driver_->cycle(left, right, slot_end);
    if (!result.ok) {
      if (++missed_cycles_ >= config_.max_missed_cycles) {
        lose_connection(now, "no reply from the wheels on " + config_.port + " for " +
                                 std::to_string(missed_cycles_) + " cycles");
      }
      return std::nullopt;
    }
    missed_cycles_ = 0;
    status_.bytes_per_cycle = static_cast<std::uint32_t>(result.bytes);
    status_.fast_sync_read = driver_->fast_sync_read();
    bool new_alert = false;
    for (std::size_t i = 0; i < 2; ++i) {
      new_alert = new_alert || (result.wheels[i].error.alert && !status_.alert[i]);
      status_.alert[i] = result.wheels[i].error.alert;
      status_.current[i] = result.wheels[i].current;
    }
    if (new_alert) {
      // An alert bit: read Hardware Error Status now rather than at the next health tick.
      next_health_ = now;
      health_phase_ = 0;
    }
    if (now >= next_health_) {
      next_health_ = now + seconds(config_.health_period);
      check_health(now);
    }
    BridgeSample sample;
    sample.wheels = result.wheels;
    odometry_.update(result.wheels[0].angle, result.wheels[1].angle, result.wheels[0].velocity,
                     result.wheels[1].velocity);
    sample.odometry = odometry_.state();
    return sample;
  } catch (const SerialError& e) {
    lose_connection(now, e.what());
  } catch (const DriverError& e) {
    // A re-arm or reboot failed: start over from the port.
    lose_connection(now, e.what());
  }
  return std::nullopt;
}

void Bridge::shutdown() {
  if (driver_ && initialized_) {
    try {
      driver_->release();
      logger()->info("wheels released (zero current, torque off)");
    } catch (const std::exception& e) {
      logger()->warn("could not release the wheels: {}", e.what());
    }
  }
  initialized_ = false;
  if (bus_) {
    const auto c = bus_->counters();
    errors_before_ += c.timeouts + c.crc_errors;
  }
  driver_.reset();
  bus_.reset();
}

BridgeStatusSnapshot Bridge::status() const {
  BridgeStatusSnapshot s = status_;
  s.counters.bus_errors = errors_before_;
  if (bus_) {
    const auto c = bus_->counters();
    s.counters.bus_errors += c.timeouts + c.crc_errors;
  }
  return s;
}

}  // namespace duo::hardware_bridge
