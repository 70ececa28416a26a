#include "duo/sim/sim_clock.hpp"

namespace duo::sim {

SimClock::Duration SimClock::now() const { return Duration(now_.load(std::memory_order_acquire)); }

void SimClock::sleep_until(Duration t) {
  if (!speed_) return;
  const Duration ahead = t - now();
  if (ahead <= Duration::zero()) return;
  const auto wall = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(std::chrono::duration<double>(ahead).count() / *speed_));
  std::unique_lock lock(mutex_);
  released_cv_.wait_until(lock, std::chrono::steady_clock::now() + wall, [&] { return released_; });
}

void SimClock::set(Duration t) {
  // One writer (the physics thread): a plain compare keeps it from going backwards.
  if (t.count() > now_.load(std::memory_order_relaxed)) {
    now_.store(t.count(), std::memory_order_release);
  }
}

void SimClock::release() {
  {
    std::lock_guard lock(mutex_);
    released_ = true;
  }
  released_cv_.notify_all();
}

}  // namespace duo::sim
