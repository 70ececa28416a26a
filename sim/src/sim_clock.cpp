#include "duo/sim/sim_clock.hpp"

namespace duo::sim {

SimClock::Duration SimClock::now() const {
  std::lock_guard lock(mutex_);
  return now_;
}

void SimClock::sleep_until(Duration t) {
  std::unique_lock lock(mutex_);
  advanced_.wait(lock, [&] { return released_ || now_ >= t; });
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
