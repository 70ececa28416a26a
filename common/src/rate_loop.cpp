#include "duo/common/rate_loop.hpp"

#include <time.h>

#include <algorithm>

namespace duo::common {

PeriodRecorder::PeriodRecorder(std::size_t window) : periods_(std::max<std::size_t>(window, 1)) {}

void PeriodRecorder::record(double period_s) {
  std::lock_guard lock(mutex_);
  periods_[next_] = period_s;
  next_ = (next_ + 1) % periods_.size();
  full_ = full_ || next_ == 0;
  ++cycles_;
}

void PeriodRecorder::count_overrun() {
  std::lock_guard lock(mutex_);
  ++overruns_;
}

LoopStats PeriodRecorder::snapshot() const {
  std::vector<double> sorted;
  LoopStats s;
  {
    std::lock_guard lock(mutex_);
    sorted.assign(periods_.begin(), full_ ? periods_.end() : periods_.begin() + next_);
    s.cycles = cycles_;
    s.overruns = overruns_;
  }
  if (sorted.empty()) return s;
  double sum = 0;
  for (double p : sorted) sum += p;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(i, sorted.size() - 1)];
  };
  s.period_mean = sum / static_cast<double>(sorted.size());
  s.period_p50 = at(0.50);
  s.period_p99 = at(0.99);
  s.period_max = sorted.back();
  s.rate_hz = s.period_mean > 0 ? 1.0 / s.period_mean : 0.0;
  return s;
}

void PeriodRecorder::reset() {
  std::lock_guard lock(mutex_);
  next_ = 0;
  full_ = false;
  cycles_ = 0;
  overruns_ = 0;
}

RateLoop::RateLoop(Clock::duration period) : period_(period) {}

namespace {
// clock_nanosleep on CLOCK_MONOTONIC with an absolute deadline: steady_clock is
// CLOCK_MONOTONIC on Linux, and TIMER_ABSTIME avoids the drift of relative sleeps.
void sleep_until(RateLoop::Clock::time_point deadline) {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(deadline.time_since_epoch()).count();
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}
}  // namespace

void RateLoop::run(const std::function<bool(Clock::time_point)>& step) {
  auto deadline = Clock::now();
  auto last = Clock::time_point{};
  while (!stop_.load()) {
    const auto now = Clock::now();
    if (last != Clock::time_point{}) {
      recorder_.record(std::chrono::duration<double>(now - last).count());
    }
    last = now;
    if (!step(now)) break;
    deadline += period_;
    const auto after = Clock::now();
    if (after > deadline) {
      // Overran: skip the missed slots instead of bursting to catch up.
      recorder_.count_overrun();
      const auto behind = (after - deadline) / period_ + 1;
      deadline += behind * period_;
    }
    sleep_until(deadline);
  }
}

}  // namespace duo::common
