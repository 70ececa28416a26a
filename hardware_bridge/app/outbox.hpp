#pragma once
// Hands what the 500 Hz cycle produced to a publishing thread, so the real-time thread never
// calls into DDS: a DDS call takes locks that DDS's own (normal-priority) threads hold, and
// on a loaded machine waiting for one of them cost the cycle up to ~20 ms (priority inversion).
// Single producer, single consumer, no lock: the producer never blocks; when the consumer
// falls behind, the newest items are dropped and counted.

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>

#include "duo/common/rate_loop.hpp"
#include "duo/hardware_bridge/bridge.hpp"

namespace duo::hardware_bridge::app {

struct OutboxItem {
  std::optional<BridgeSample> sample;          // -> joint_states
  bool odometry{false};                        // also -> odom
  std::optional<BridgeStatusSnapshot> status;  // -> bridge_status
  duo::common::LoopStats loop;
};

class Outbox {
 public:
  static constexpr std::size_t kCapacity = 256;

  //! Producer side (the cycle thread). False when full (the item is dropped).
  bool push(OutboxItem item) {
    const auto head = head_.load(std::memory_order_relaxed);
    const auto next = (head + 1) % kCapacity;
    if (next == tail_.load(std::memory_order_acquire)) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    items_[head] = std::move(item);
    head_.store(next, std::memory_order_release);
    events_.fetch_add(1, std::memory_order_release);
    events_.notify_one();
    return true;
  }

  //! Consumer side: the next item, blocking until there is one or close() was called.
  std::optional<OutboxItem> pop() {
    while (true) {
      // Read the event count before looking, so a push in between wakes the wait below.
      const auto events = events_.load(std::memory_order_acquire);
      const auto tail = tail_.load(std::memory_order_relaxed);
      const auto head = head_.load(std::memory_order_acquire);
      if (tail != head) {
        OutboxItem item = std::move(items_[tail]);
        tail_.store((tail + 1) % kCapacity, std::memory_order_release);
        return item;
      }
      if (closed_.load()) return std::nullopt;
      events_.wait(events);
    }
  }

  void close() {
    closed_.store(true);
    events_.fetch_add(1, std::memory_order_release);
    events_.notify_all();
  }

  std::uint64_t dropped() const { return dropped_.load(); }

 private:
  std::array<OutboxItem, kCapacity> items_{};
  std::atomic<std::size_t> head_{0};
  std::atomic<std::size_t> tail_{0};
  std::atomic<std::uint32_t> events_{0};
  std::atomic<bool> closed_{false};
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace duo::hardware_bridge::app
