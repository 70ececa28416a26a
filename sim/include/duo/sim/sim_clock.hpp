#pragma once
// The simulated clock the emulated servos live on: it moves only when the physics steps, so
// their Bus Watchdog and Return Delay Time follow simulated time at any --speed.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

#include "duo/dynamixel_emulation/emulator_clock.hpp"

namespace duo::sim {

class SimClock final : public hardware_bridge::EmulatorClock {
 public:
  //! `speed` is the run's pace (simulated seconds per wall second; nullopt = as fast as
  //! possible). It bounds how long a sleeper waits in wall time, see sleep_until.
  explicit SimClock(std::optional<double> speed = 1.0) : speed_(speed) {}

  Duration now() const override;
  //! Blocks until the simulation reaches `t`, or until release(), but never longer in wall
  //! time than (t - now) / speed: a servo's reply delay is not stretched when the simulation
  //! thread is descheduled for a moment (a real servo answers on time regardless), and at
  //! --speed max it is not waited for at all.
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
  std::optional<double> speed_;
};

}  // namespace duo::sim
