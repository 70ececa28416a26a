#pragma once
// Runs a Bridge at its cycle rate on a thread of its own, as duo-bridge does, and keeps the
// latest status for the test thread to look at.

#include <atomic>
#include <mutex>
#include <thread>

#include "duo/common/rate_loop.hpp"
#include "duo/hardware_bridge/bridge.hpp"
#include "duo/hardware_bridge/realtime.hpp"

namespace duo::hardware_bridge::test {

class BridgeRunner {
 public:
  explicit BridgeRunner(Bridge& bridge) : bridge_(bridge) {
    thread_ = std::thread([this] {
      // As duo-bridge does: a loaded test machine must not make the timing tests flaky.
      (void)set_realtime_priority(bridge_.config().realtime_priority);
      duo::common::RateLoop loop(
          std::chrono::microseconds(static_cast<long>(1e6 / bridge_.config().cycle_rate)));
      loop.run([this](auto now) {
        if (!paused_.load()) {
          const auto sample = bridge_.step(now);
          std::lock_guard lock(mutex_);
          status_ = bridge_.status();
          if (sample) {
            sample_ = *sample;
            ++samples_;
          }
        }
        return !stop_.load();
      });
    });
  }
  ~BridgeRunner() {
    stop_.store(true);
    thread_.join();
  }
  BridgeStatusSnapshot status() const {
    std::lock_guard lock(mutex_);
    return status_;
  }
  std::uint64_t samples() const {
    std::lock_guard lock(mutex_);
    return samples_;
  }
  BridgeSample sample() const {
    std::lock_guard lock(mutex_);
    return sample_;
  }
  //! Stops stepping (the bridge stalls, as a hung process would) or resumes.
  void pause(bool paused) { paused_.store(paused); }

 private:
  Bridge& bridge_;
  mutable std::mutex mutex_;
  BridgeStatusSnapshot status_;
  BridgeSample sample_;
  std::uint64_t samples_{0};
  std::atomic<bool> stop_{false};
  std::atomic<bool> paused_{false};
  std::thread thread_;
};

}  // namespace duo::hardware_bridge::test
