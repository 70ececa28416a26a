#include "duo/localizer/lds01_driver.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "duo/common/log.hpp"
#include "duo/hardware_bridge/serial_port.hpp"

namespace duo::localizer {
namespace {

auto logger() { return duo::log::get("lds01"); }

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

// How long one read waits for a first byte: it bounds how late stop() is noticed.
constexpr auto kReadTimeout = std::chrono::milliseconds(50);

Lds01DriverOptions checked(Lds01DriverOptions o) {
  if (o.port.empty()) throw std::invalid_argument("LDS-01 driver: the port is empty");
  if (!hardware_bridge::is_standard_baud(o.baud)) {
    throw std::invalid_argument("LDS-01 driver: baud " + std::to_string(o.baud) +
                                " is not a standard rate");
  }
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(o.silence_timeout)) {
    throw std::invalid_argument("LDS-01 driver: silence_timeout must be a positive time");
  }
  if (!positive(o.reconnect_backoff_min) || !positive(o.reconnect_backoff_max) ||
      o.reconnect_backoff_min > o.reconnect_backoff_max) {
    throw std::invalid_argument(
        "LDS-01 driver: reconnect backoff must be positive, min at most max");
  }
  if (!o.clock) o.clock = system_seconds;
  return o;
}

}  // namespace

double system_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

Lds01Driver::Lds01Driver(Lds01DriverOptions options, RevolutionCallback on_revolution,
                         StateCallback on_state)
    : options_(checked(std::move(options))),
      on_revolution_(std::move(on_revolution)),
      on_state_(std::move(on_state)),
      decoder_(options_.decoder),
      backoff_(seconds(options_.reconnect_backoff_min)) {
  thread_ = std::thread([this] { run(); });
}

Lds01Driver::~Lds01Driver() { stop(); }

void Lds01Driver::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

Lds01DriverStats Lds01Driver::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void Lds01Driver::run() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (stop_) break;
      if (!serial_) {
        // Waiting out the backoff, woken early only by stop().
        if (wake_.wait_until(lock, next_attempt_, [this] { return stop_; })) break;
      }
    }
    if (!serial_) {
      open_port();
    } else {
      read_once();
    }
  }
  close_port(true);
}

void Lds01Driver::open_port() {
  try {
    serial_ = std::make_unique<hardware_bridge::SerialPort>(options_.port, options_.baud);
    serial_->discard_input();  // bytes of an earlier stream: their arrival times are stale
    const std::uint8_t start = lds01::kStartCommand;
    serial_->write(std::span(&start, 1));
  } catch (const hardware_bridge::SerialError& e) {
    serial_.reset();
    {
      std::lock_guard lock(mutex_);
      ++stats_.open_failures;
      stats_.last_error = e.what();
    }
    next_attempt_ = Clock::now() + backoff_;
    backoff_ = std::min(backoff_ * 2, seconds(options_.reconnect_backoff_max));
    report(false, e.what());
    return;
  }
  decoder_.reset();
  last_byte_ = Clock::now();  // the silence timeout runs from 'b'
  std::lock_guard lock(mutex_);
  ++stats_.opens;
  logger()->debug("{} open at {} baud, motor started ('b')", options_.port, options_.baud);
}

void Lds01Driver::read_once() {
  std::array<std::uint8_t, 4096> buffer;
  std::size_t n = 0;
  try {
    n = serial_->read(buffer, kReadTimeout);
  } catch (const hardware_bridge::SerialError& e) {
    lose(e.what());
    return;
  }
  const double arrival = options_.clock();
  const auto now = Clock::now();
  if (n == 0) {
    if (now - last_byte_ > seconds(options_.silence_timeout)) {
      lose(fmt::format("no bytes from the LDS-01 on {} for {:.1f} s", options_.port,
                       options_.silence_timeout));
    }
    return;
  }
  last_byte_ = now;
  const auto revolutions = decoder_.feed(std::span(buffer).first(n), arrival);
  {
    std::lock_guard lock(mutex_);
    stats_.bytes += n;
    stats_.decoder = decoder_.stats();
    if (!stats_.connected) {
      stats_.connected = true;
      if (ever_connected_) ++stats_.reconnects;
    }
  }
  if (!reported_connected_) {
    backoff_ = seconds(options_.reconnect_backoff_min);
    if (ever_connected_) logger()->info("LDS-01 on {} back", options_.port);
    ever_connected_ = true;
    report(true, options_.port);
  }
  if (!on_revolution_) return;
  for (const auto& r : revolutions) {
    try {
      on_revolution_(r);
    } catch (const std::exception& e) {
      // The owner's failure must not end the reading: the next revolution may go through.
      logger()->error("LDS-01: the revolution's consumer failed: {}", e.what());
    }
  }
}

void Lds01Driver::lose(const std::string& why) {
  close_port(false);
  {
    std::lock_guard lock(mutex_);
    ++stats_.losses;
    stats_.connected = false;
    stats_.last_error = why;
    stats_.decoder = decoder_.stats();
  }
  next_attempt_ = Clock::now() + backoff_;
  backoff_ = std::min(backoff_ * 2, seconds(options_.reconnect_backoff_max));
  report(false, why);
}

void Lds01Driver::report(bool connected, const std::string& why) {
  // Each change once; a failure again only when its reason changes (no log line per retry).
  if (connected ? reported_connected_ : !reported_connected_ && why == last_reported_) return;
  if (!connected) {
    logger()->warn("LDS-01: {} (reopening every {:.1f} s at most)", why,
                   options_.reconnect_backoff_max);
  } else {
    logger()->info("LDS-01 on {} streaming", why);
  }
  reported_connected_ = connected;
  last_reported_ = why;
  if (on_state_) on_state_(connected, why);
}

void Lds01Driver::close_port(bool stop_motor) {
  if (!serial_) return;
  if (stop_motor) {
    try {
      const std::uint8_t stop = lds01::kStopCommand;
      serial_->write(std::span(&stop, 1));
      logger()->debug("{}: motor stopped ('e')", options_.port);
    } catch (const hardware_bridge::SerialError& e) {
      logger()->warn("LDS-01: could not stop the motor: {}", e.what());
    }
  }
  serial_.reset();
  std::lock_guard lock(mutex_);
  stats_.connected = false;
}

}  // namespace duo::localizer
