#pragma once
// Pacing simulated time against the wall clock: --speed X runs X simulated seconds per wall
// second; "max" runs as fast as the machine allows.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace duo::sim {

//! The speeds --speed accepts besides "max": slower than 1/100 of real time a second takes
//! minutes (1e-9 is a typo, not a speed); faster than 1000x no machine keeps up anyway.
inline constexpr double kMinSpeed = 0.01;
inline constexpr double kMaxSpeed = 1000;

//! "max" -> nullopt; a number in [kMinSpeed, kMaxSpeed] -> that factor. Throws
//! std::invalid_argument naming the bad text (escaped, cut short).
std::optional<double> parse_speed(const std::string& text);

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  //! `speed`: simulated seconds per wall second, nullopt = no pacing. `max_lag`: when the
  //! simulation falls further behind than this (wall time), it stops trying to catch up and
  //! re-anchors, so a stall is not followed by a burst of steps.
  explicit Pacer(std::optional<double> speed,
                 std::chrono::milliseconds max_lag = std::chrono::milliseconds(100));

  //! Anchors simulated time `sim_time` at wall time `now`.
  void start(double sim_time, Clock::time_point now = Clock::now());
  //! Waits until `sim_time` is due, in slices of at most 10 ms so that `stop` is honoured
  //! promptly. Returns false when `stop` said so.
  bool wait_until_due(double sim_time, const std::function<bool()>& stop);
  //! The wall time at which `sim_time` is due (now for an unpaced run).
  Clock::time_point due(double sim_time) const;
  std::uint64_t resets() const { return resets_; }
  std::optional<double> speed() const { return speed_; }

 private:
  std::optional<double> speed_;
  std::chrono::milliseconds max_lag_;
  double anchor_sim_{0.0};
  Clock::time_point anchor_wall_{};
  std::uint64_t resets_{0};
};

}  // namespace duo::sim
