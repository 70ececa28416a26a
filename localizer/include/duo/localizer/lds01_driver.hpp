#pragma once
// The LDS-01 on its serial port: opens it at 230400 baud (hardware_bridge::SerialPort), starts
// the motor ('b'), reads on its own thread into an Lds01Decoder and hands each Revolution on.
// A port that goes away (a hang-up, an error, or no byte for silence_timeout) is closed and
// reopened with a doubling backoff, as the bridge reopens its servos' port, and 'b' sent again.
// stop() (and the destructor) sends 'e', so the motor stops, and joins the thread.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "duo/localizer/lds01_protocol.hpp"

namespace duo::hardware_bridge {
class SerialPort;
}

namespace duo::localizer {

//! The host's clock for scan stamps: std::chrono::system_clock in seconds since the epoch,
//! the clock the bridge stamps odometry with. (A program that shifts its wall clock for tests
//! passes its own, e.g. services::wall_seconds, as Lds01DriverOptions::clock.)
double system_seconds();

struct Lds01DriverOptions {
  std::string port;  // e.g. /dev/ttyUSB0 or a pty's link
  int baud{lds01::kBaud};
  //! [s] without a byte while the port is open ('b' sent): the scanner counts as gone.
  double silence_timeout{1.0};
  //! [s] the wait before reopening after a loss, doubled per failed attempt up to the max, back
  //! to the min once bytes flow (the bridge's reconnect_backoff_min/max).
  double reconnect_backoff_min{0.1};
  double reconnect_backoff_max{2.0};
  Lds01DecoderOptions decoder;
  //! Host time [s]; system_seconds when empty. Read when each read returns.
  std::function<double()> clock;
};

struct Lds01DriverStats {
  bool connected{false};           // the port is open and bytes are coming
  std::uint64_t opens{0};          // times the port was opened and 'b' sent
  std::uint64_t reconnects{0};     // connections after the first (bytes flowing again)
  std::uint64_t losses{0};         // hang-ups, errors, silences of an open port
  std::uint64_t open_failures{0};  // attempts that could not open the port or send 'b'
  std::uint64_t bytes{0};          // read from the port
  std::string last_error;          // the last loss or failure, one line ("" while none)
  Lds01DecoderStats decoder;       // over every connection
};

class Lds01Driver {
 public:
  //! Both run on the driver's thread. on_state(connected, why): true when bytes start to flow
  //! (why: the port), false on a loss or a failure to open (why: what went wrong), once per
  //! change and again only when the reason changes. An exception from on_revolution is
  //! logged and the reading goes on.
  using RevolutionCallback = std::function<void(const Revolution&)>;
  using StateCallback = std::function<void(bool connected, const std::string& why)>;

  //! Starts the thread, which opens the port (a failure is retried, not thrown). Throws
  //! std::invalid_argument for bad options (empty port, a baud that is not standard,
  //! non-positive times, backoff_min above backoff_max).
  Lds01Driver(Lds01DriverOptions options, RevolutionCallback on_revolution,
              StateCallback on_state = {});
  ~Lds01Driver();
  Lds01Driver(const Lds01Driver&) = delete;
  Lds01Driver& operator=(const Lds01Driver&) = delete;

  //! Sends 'e' (when the port is open), closes it and joins the thread. Idempotent.
  void stop();
  //! Thread-safe.
  Lds01DriverStats stats() const;
  const std::string& port() const { return options_.port; }

 private:
  using Clock = std::chrono::steady_clock;
  void run();
  void open_port();
  void read_once();
  void lose(const std::string& why);
  void report(bool connected, const std::string& why);
  void close_port(bool stop_motor);

  Lds01DriverOptions options_;
  RevolutionCallback on_revolution_;
  StateCallback on_state_;

  // The thread's own.
  std::unique_ptr<hardware_bridge::SerialPort> serial_;
  Lds01Decoder decoder_;
  Clock::time_point last_byte_{};
  Clock::time_point next_attempt_{};
  Clock::duration backoff_{};
  std::string last_reported_;
  bool reported_connected_{false};
  bool ever_connected_{false};

  mutable std::mutex mutex_;  // stats_, stop_
  std::condition_variable wake_;
  bool stop_{false};
  Lds01DriverStats stats_;
  std::thread thread_;
};

}  // namespace duo::localizer
