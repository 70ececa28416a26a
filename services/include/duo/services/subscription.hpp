#pragma once
// A typed reader on one topic: a callback per sample, and the latest sample with its age.

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "duo/services/endpoint.hpp"

namespace duo::services {

class Node;

template <typename T>
class Subscription {
 public:
  using Clock = std::chrono::steady_clock;
  using Callback = std::function<void(const T&)>;

  ~Subscription() {
    if (endpoint_) endpoint_->close();
  }

  const std::string& topic() const { return topic_; }
  std::size_t publisher_count() const { return endpoint_->matches().count(); }
  bool wait_for_publishers(std::size_t n, std::chrono::milliseconds timeout) const {
    return endpoint_->matches().wait_for(n, timeout);
  }

  //! The most recent sample, and when (local steady clock) it arrived.
  std::optional<T> latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }
  std::optional<Clock::time_point> latest_time() const {
    std::lock_guard lock(mutex_);
    return latest_time_;
  }
  std::uint64_t received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  friend class Node;
  Subscription(std::string topic, Callback callback)
      : topic_(std::move(topic)), callback_(std::move(callback)) {}

  ReaderEndpoint::SampleHandler sample_handler() {
    return [this](void* sample, const SampleMeta&) {
      const T& message = *static_cast<const T*>(sample);
      {
        std::lock_guard lock(mutex_);
        latest_ = message;
        latest_time_ = Clock::now();
        ++received_;
      }
      if (callback_) callback_(message);
    };
  }
  void attach(std::shared_ptr<ReaderEndpoint> endpoint) { endpoint_ = std::move(endpoint); }

  std::string topic_;
  Callback callback_;
  mutable std::mutex mutex_;
  std::optional<T> latest_;
  std::optional<Clock::time_point> latest_time_;
  std::uint64_t received_{0};
  std::shared_ptr<ReaderEndpoint> endpoint_;
};

}  // namespace duo::services
