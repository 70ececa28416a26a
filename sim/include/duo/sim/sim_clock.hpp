#pragma once
// The simulated clock the emulated servos live on: it moves only when the physics steps, so
// their Bus Watchdog and Return Delay Time follow simulated time at any --speed.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "duo/hardware_bridge/emulator_clock.hpp"

namespace duo::sim {

class SimClock final : public hardware_bridge::EmulatorClock {
 public:
  Duration now() const override;
  //! Blocks until the simulation reaches `t`, or until release().
  void sleep_until(Duration t) override;
  //! Moves to `t` (never backwards) and wakes the sleepers it reached.
  void set(Duration t);
  //! From now on sleep_until returns at once: the simulation stops, nobody waits for it.
  void release();

 private:
  mutable std::mutex mutex_;
  std::condition_variable advanced_;
  Duration now_{Duration::zero()};
  bool released_{false};
};

}  // namespace duo::sim
