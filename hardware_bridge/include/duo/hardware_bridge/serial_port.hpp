#pragma once
// A raw serial line to a Dynamixel bus (U2D2 / OpenCR pass-through / a pty): termios raw 8N1,
// any standard baud up to 4 Mbps through termios2, the kernel's low-latency flag, the FTDI
// latency timer checked, and reads with a deadline.

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace duo::hardware_bridge {

//! A failure of the port; `disconnected()` when the device went away (unplugged, pty closed)
//! rather than a single call failing.
class SerialError : public std::runtime_error {
 public:
  SerialError(const std::string& what, int error_number, bool disconnected);
  int error_number() const { return errno_; }
  bool disconnected() const { return disconnected_; }

 private:
  int errno_;
  bool disconnected_;
};

//! True for the rates the port accepts: the standard UART rates from 9600 to 4 000 000.
bool is_standard_baud(int baud);

class SerialPort {
 public:
  //! Opens `path` exclusively and configures it. Throws std::invalid_argument for a baud that
  //! is not standard, SerialError naming the port (and errno) otherwise.
  SerialPort(std::string path, int baud, bool low_latency = true);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  //! Writes all of `bytes` (waiting for room up to `timeout`). Throws SerialError.
  void write(std::span<const std::uint8_t> bytes,
             std::chrono::microseconds timeout = std::chrono::milliseconds(20));
  //! Reads what is there, waiting up to `timeout` for the first byte; 0 on timeout.
  //! Throws SerialError (disconnected on a hang-up).
  std::size_t read(std::span<std::uint8_t> buffer, std::chrono::microseconds timeout);
  //! Drops unread input (stale bytes of an earlier, timed-out reply).
  void discard_input();

  const std::string& path() const { return path_; }
  int baud() const { return baud_; }
  //! The time one byte takes on the wire: 10 bits (start, 8 data, stop) [s].
  double byte_time() const { return 10.0 / baud_; }
  //! The FTDI latency timer [ms] after opening, when the device is an FTDI USB serial.
  std::optional<int> latency_timer_ms() const { return latency_timer_ms_; }
  bool low_latency_set() const { return low_latency_set_; }

 private:
  void set_low_latency();
  void check_ftdi_latency_timer();

  std::string path_;
  int baud_;
  int fd_{-1};
  bool low_latency_set_{false};
  std::optional<int> latency_timer_ms_;
};

}  // namespace duo::hardware_bridge
