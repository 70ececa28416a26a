#pragma once
// duo-sim's standard output contract (docs/simulator.md, "Paths"): "pty <robot> <device>
// [<link>]" per robot, "lidar <robot> <device> [<link>]" per robot when the scanners are on,
// then "ready", and on exit "summary {json}". Fed line by line from the
// reader thread of the simulator's pipe; read from the demo's thread.

#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace duo::cli::demo {

struct SimContacts {
  int robot_robot{0};
  int robot_obstacle{0};
  int robot_object{0};
};

struct SimOutputState {
  std::map<std::string, std::string> ports;        // robot -> the link (or the device without one)
  std::map<std::string, std::string> lidar_ports;  // robot -> its scanner's link (or device)
  bool ready{false};
  //! Wall clock [s since the epoch] when "ready" arrived: the simulator stamps its outputs with
  //! the wall clock read just after printing it, plus simulated time; so trace time t is at
  //! wall time ready_wall + t (within the pipe's latency, well under a millisecond).
  double ready_wall{0};
  std::optional<SimContacts> summary;
  std::string bad_line;  // the first line that broke the contract, if any
};

class SimOutput {
 public:
  //! Handles one line; `wall_now` is the wall clock at its arrival [s since the epoch].
  void on_line(const std::string& line, double wall_now);
  SimOutputState state() const;

 private:
  mutable std::mutex mutex_;
  SimOutputState state_;
};

}  // namespace duo::cli::demo
