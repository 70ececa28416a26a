#pragma once
// The peers an endpoint has matched, which threads can wait for with a deadline.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <set>

#include "duo/services/identity.hpp"

namespace duo::services {

//! Counts matched peers and lets a thread wait for a count, with a deadline.
class MatchTracker {
 public:
  void on_change(const Guid& peer, bool matched);
  std::size_t count() const;
  bool has(const Guid& peer) const;
  bool wait_for(std::size_t n, std::chrono::milliseconds timeout) const;
  bool wait_for_peer(const Guid& peer, std::chrono::milliseconds timeout) const;
  void set_on_change(std::function<void(std::size_t)> f);

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::set<Guid> peers_;
  std::function<void(std::size_t)> on_change_;
};

}  // namespace duo::services
