#include "duo/hardware_bridge/serial_port.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "duo/common/log.hpp"
#include "duo/hardware_bridge/line_speed.hpp"

namespace duo::hardware_bridge {

namespace {

constexpr std::array kStandardBauds = {9600,    19200,   38400,   57600,   115200,  230400,
                                       460800,  500000,  576000,  921600,  1000000, 1152000,
                                       1500000, 2000000, 2500000, 3000000, 3500000, 4000000};

bool is_hangup_errno(int e) { return e == EIO || e == ENXIO || e == ENODEV || e == EBADF; }

std::string errno_text(int e) { return std::strerror(e); }

int poll_ms(std::chrono::microseconds timeout) {
  // poll() has millisecond resolution: round up so a 300 µs deadline is not a busy spin.
  const auto us = std::max<std::int64_t>(0, timeout.count());
  return static_cast<int>((us + 999) / 1000);
}

}  // namespace

SerialError::SerialError(const std::string& what, int error_number, bool disconnected)
    : std::runtime_error(what), errno_(error_number), disconnected_(disconnected) {}

bool is_standard_baud(int baud) {
  return std::find(kStandardBauds.begin(), kStandardBauds.end(), baud) != kStandardBauds.end();
}

SerialPort::SerialPort(std::string path, int baud, bool low_latency)
    : path_(std::move(path)), baud_(baud) {
  if (!is_standard_baud(baud)) {
    throw std::invalid_argument("serial port " + path_ + ": baud " + std::to_string(baud) +
                                " is not a standard rate between 9600 and 4000000");
  }
  fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    throw SerialError("cannot open serial port " + path_ + ": " + errno_text(e), e,
                      e == ENOENT || e == ENXIO || e == ENODEV || e == EIO);
  }
  // One bridge per bus: a second process on the same line would corrupt every packet.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw SerialError("serial port " + path_ + " is in use by another process", e, false);
  }
  if (const int e = set_raw_line(fd_, baud); e != 0) {
    ::close(fd_);
    fd_ = -1;
    throw SerialError("cannot configure serial port " + path_ + " at " + std::to_string(baud) +
                          " baud: " + errno_text(e),
                      e, is_hangup_errno(e));
  }
  if (low_latency) set_low_latency();
  check_ftdi_latency_timer();
  ::ioctl(fd_, TCFLSH, 2 /* TCIOFLUSH */);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::set_low_latency() {
  // ASYNC_LOW_LATENCY asks the driver to push received bytes to the reader at once; ptys and
  // many USB adapters do not implement TIOCSSERIAL, which is not an error.
  serial_struct ss{};
  if (::ioctl(fd_, TIOCGSERIAL, &ss) != 0) {
    duo::log::get("bridge")->debug("{}: no TIOCGSERIAL ({}), low-latency flag not set", path_,
                                   errno_text(errno));
    return;
  }
  ss.flags |= ASYNC_LOW_LATENCY;
  if (::ioctl(fd_, TIOCSSERIAL, &ss) == 0) {
    low_latency_set_ = true;
  } else {
    duo::log::get("bridge")->debug("{}: cannot set ASYNC_LOW_LATENCY: {}", path_,
                                   errno_text(errno));
  }
}

void SerialPort::check_ftdi_latency_timer() {
  // An FTDI chip (U2D2) holds received bytes up to its latency timer, 16 ms by default, before
  // sending a USB packet: a 500 Hz cycle needs 1 ms. The kernel exposes it in sysfs.
  std::error_code ec;
  const auto real = std::filesystem::canonical(path_, ec);
  if (ec) return;
  const auto timer =
      std::filesystem::path("/sys/bus/usb-serial/devices") / real.filename() / "latency_timer";
  std::ifstream in(timer);
  int ms = 0;
  if (!(in >> ms)) return;
  if (ms > 1) {
    std::ofstream out(timer);
    out << 1;
    out.close();
    std::ifstream again(timer);
    int now = ms;
    again >> now;
    if (now > 1) {
      duo::log::get("bridge")->warn(
          "{}: FTDI latency timer is {} ms and cannot be set to 1 ms (no permission on {}): "
          "replies will be late and the 500 Hz cycle will not hold. Install the udev rule of "
          "docs/hardware_bridge.md",
          path_, now, timer.string());
    }
    ms = now;
  }
  latency_timer_ms_ = ms;
}

void SerialPort::write(std::span<const std::uint8_t> bytes, std::chrono::microseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    const int e = errno;
    if (n < 0 && e != EAGAIN && e != EINTR) {
      throw SerialError("write to " + path_ + " failed: " + errno_text(e), e, is_hangup_errno(e));
    }
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw SerialError("write to " + path_ + " timed out", ETIMEDOUT, false);
    }
    pollfd pfd{fd_, POLLOUT, 0};
    ::poll(&pfd, 1, poll_ms(left));
    if (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) {
      throw SerialError("serial port " + path_ + " hung up", EIO, true);
    }
  }
}

std::size_t SerialPort::read(std::span<std::uint8_t> buffer, std::chrono::microseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n > 0) return static_cast<std::size_t>(n);
    const int e = errno;
    if (n < 0 && e != EAGAIN && e != EINTR) {
      throw SerialError("read from " + path_ + " failed: " + errno_text(e), e, is_hangup_errno(e));
    }
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return 0;
    pollfd pfd{fd_, POLLIN, 0};
    // Sub-millisecond deadlines: ppoll takes a timespec.
    const timespec ts{static_cast<time_t>(left.count() / 1'000'000),
                      static_cast<long>(left.count() % 1'000'000) * 1000};
    const int r = ::ppoll(&pfd, 1, &ts, nullptr);
    if (r < 0 && errno != EINTR) {
      throw SerialError("poll on " + path_ + " failed: " + errno_text(errno), errno, false);
    }
    if (r > 0 && (pfd.revents & (POLLHUP | POLLERR | POLLNVAL))) {
      // A hung-up tty polls readable too, and with VMIN=0 its read() returns 0 both for "no
      // data" and after a hang-up: only the poll flags tell them apart. Take what is left.
      const ssize_t last = ::read(fd_, buffer.data(), buffer.size());
      if (last > 0) return static_cast<std::size_t>(last);
      throw SerialError("serial port " + path_ + " hung up (device unplugged?)", EIO, true);
    }
  }
}

void SerialPort::discard_input() {
  // Read and drop rather than TCIFLUSH: flushing takes the tty buffer's mutex, which the
  // kernel's (normal-priority) receive worker holds while it delivers bytes; on a loaded
  // machine the real-time cycle thread then waited milliseconds behind a preempted worker.
  std::uint8_t sink[256];
  for (int i = 0; i < 64; ++i) {
    if (::read(fd_, sink, sizeof sink) <= 0) return;
  }
}

}  // namespace duo::hardware_bridge
