#pragma once
// A fixed-rate loop with period statistics, for the 100 Hz and 500 Hz loops.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace duo::common {

//! Period statistics over a window of cycles [s].
struct LoopStats {
  double rate_hz{0};
  double period_mean{0};
  double period_p50{0};
  double period_p99{0};
  double period_max{0};
  std::uint64_t cycles{0};    // since start
  std::uint64_t overruns{0};  // since start: cycles whose work outlasted the period
};

//! Collects periods and work times; thread-safe snapshot(). The window keeps the last
//! `window` periods so p99 reflects recent behaviour.
class PeriodRecorder {
 public:
  explicit PeriodRecorder(std::size_t window = 5000);
  void record(double period_s);
  void count_overrun();
  LoopStats snapshot() const;
  void reset();

 private:
  mutable std::mutex mutex_;
  std::vector<double> periods_;  // ring buffer
  std::size_t next_{0};
  bool full_{false};
  std::uint64_t cycles_{0};
  std::uint64_t overruns_{0};
};

//! Runs `step` every `period` on the calling thread until stop() (from any thread) or until
//! step returns false. Deadlines are absolute (no drift); an overrun skips to the next slot
//! rather than bursting to catch up.
class RateLoop {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RateLoop(Clock::duration period);
  RateLoop(const RateLoop&) = delete;
  RateLoop& operator=(const RateLoop&) = delete;

  //! step(now) -> keep running?
  void run(const std::function<bool(Clock::time_point)>& step);
  void stop() { stop_.store(true); }
  bool stopping() const { return stop_.load(); }
  LoopStats stats() const { return recorder_.snapshot(); }
  Clock::duration period() const { return period_; }

 private:
  Clock::duration period_;
  std::atomic<bool> stop_{false};
  PeriodRecorder recorder_;
};

}  // namespace duo::common
