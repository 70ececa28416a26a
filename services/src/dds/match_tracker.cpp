#include "duo/services/match_tracker.hpp"

namespace duo::services {

void MatchTracker::on_change(const Guid& peer, bool matched) {
  std::function<void(std::size_t)> notify;
  std::size_t n = 0;
  {
    std::lock_guard lock(mutex_);
    if (matched) {
      peers_.insert(peer);
    } else {
      peers_.erase(peer);
    }
    n = peers_.size();
    notify = on_change_;
  }
  cv_.notify_all();
  if (notify) notify(n);
}

std::size_t MatchTracker::count() const {
  std::lock_guard lock(mutex_);
  return peers_.size();
}

bool MatchTracker::has(const Guid& peer) const {
  std::lock_guard lock(mutex_);
  return peers_.count(peer) > 0;
}

bool MatchTracker::wait_for(std::size_t n, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return peers_.size() >= n; });
}

bool MatchTracker::wait_for_peer(const Guid& peer, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return peers_.count(peer) > 0; });
}

void MatchTracker::set_on_change(std::function<void(std::size_t)> f) {
  std::lock_guard lock(mutex_);
  on_change_ = std::move(f);
}

}  // namespace duo::services
