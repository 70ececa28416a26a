#pragma once
// The clock the emulated servos live on. Tests and the bridge's benchmark use the steady
// clock; a simulator supplies its own (simulated time), so the Bus Watchdog and the return
// delay follow simulated time.

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace duo::hardware_bridge {

class EmulatorClock {
 public:
  using Duration = std::chrono::nanoseconds;  // time since the clock's own epoch
  virtual ~EmulatorClock() = default;
  //! Now, since the clock's epoch. Thread-safe, monotonic.
  virtual Duration now() const = 0;
  //! Returns at or after `t` (the emulator waits its Return Delay Time with it).
  virtual void sleep_until(Duration t) = 0;
};

//! std::chrono::steady_clock.
class SteadyEmulatorClock final : public EmulatorClock {
 public:
  Duration now() const override;
  void sleep_until(Duration t) override;
};

//! A clock that only moves when told to (tests). sleep_until jumps forward to its target,
//! so a reply delay costs no real time.
class ManualEmulatorClock final : public EmulatorClock {
 public:
  explicit ManualEmulatorClock(Duration start = Duration::zero()) : now_(start) {}
  Duration now() const override;
  void sleep_until(Duration t) override;
  void advance(Duration dt);
  void set(Duration t);  // never backwards: an earlier t is ignored

 private:
  mutable std::mutex mutex_;
  Duration now_;
};

}  // namespace duo::hardware_bridge
