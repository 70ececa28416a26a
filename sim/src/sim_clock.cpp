#include "duo/sim/sim_clock.hpp"

namespace duo::sim {

SimClock::Duration SimClock::now() const {
  std::lock_guard lock(mutex_);
  return now_;
}

void SimClock::sleep_until(Duration t) {
  std::unique_lock lock(mutex_);
  if (released_ || now_ >= t || !speed_) return;
  const auto wall_bound = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(std::chrono::duration<double>(t - now_).count() / *speed_));
  advanced_.wait_until(lock, std::chrono::steady_clock::now() + wall_bound,
                       [&] { return released_ || now_ >= t; });
}

void SimClock::set(Duration t) {
  {
    std::lock_guard lock(mutex_);
    if (t <= now_) return;
    now_ = t;
  }
  advanced_.notify_all();
}

void SimClock::release() {
  {
    std::lock_guard lock(mutex_);
    released_ = true;
  }
  advanced_.notify_all();
}

}  // namespace duo::sim
