#include "duo/dynamixel_emulation/emulator_clock.hpp"

#include <thread>

namespace duo::hardware_bridge {

EmulatorClock::Duration SteadyEmulatorClock::now() const {
  return std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now().time_since_epoch());
}

void SteadyEmulatorClock::sleep_until(Duration t) {
  std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(t)));
}

EmulatorClock::Duration ManualEmulatorClock::now() const {
  std::lock_guard lock(mutex_);
  return now_;
}

void ManualEmulatorClock::sleep_until(Duration t) { set(t); }

void ManualEmulatorClock::advance(Duration dt) {
  std::lock_guard lock(mutex_);
  if (dt > Duration::zero()) now_ += dt;
}

void ManualEmulatorClock::set(Duration t) {
  std::lock_guard lock(mutex_);
  if (t > now_) now_ = t;
}

}  // namespace duo::hardware_bridge
