#pragma once
// The simulated clock the emulated servos live on: it moves only when the physics steps, so
// their Bus Watchdog follows simulated time at any --speed.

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
  //! possible). It turns a servo's reply delay into wall time, see sleep_until.
  explicit SimClock(std::optional<double> speed = 1.0) : speed_(speed) {}

  //! Lock-free: the servos' answering threads read it for every request and must never wait
  //! for the physics thread.
  Duration now() const override;
  //! A servo's Return Delay Time: sleeps (t - now) / speed of wall time, or until release(),
  //! and not at all at --speed max or when `t` has passed. It does not wait for the physics
  //! to step: a real servo answers after its delay whatever else the machine does, and a
  //! reply that waited for the next step would come early or late by up to a step.
  void sleep_until(Duration t) override;
  //! Moves to `t` (never backwards).
  void set(Duration t);
  //! From now on sleep_until returns at once: the simulation stops, nobody waits for it.
  void release();

 private:
  std::atomic<Duration::rep> now_{0};
  std::mutex mutex_;
  std::condition_variable released_cv_;
  bool released_{false};
  std::optional<double> speed_;
};

}  // namespace duo::sim
