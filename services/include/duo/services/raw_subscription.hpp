#pragma once
// A raw ("generic") reader, as rosbag2's generic subscription: it delivers each sample's
// serialized bytes, undecoded, on a topic whose type is known only by its DDS name (as
// discovery tells it, GraphEndpoint::type). What a recorder needs; typed code uses
// Subscription<T>.

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "duo/services/endpoint.hpp"

namespace duo::services {

class Node;

//! One sample as it came: the serialized payload exactly as on the wire (the 4-byte CDR
//! encapsulation header, then the CDR body; what rosbag2 stores as "cdr").
struct RawMessage {
  std::span<const std::uint8_t> cdr;
  //! The writer's timestamp of the sample (DDS source timestamp) [ns since the Unix epoch];
  //! 0 when the writer sent none.
  std::int64_t source_time_ns{0};
};

//! The take buffer of a raw reader (what its type support deserialises into).
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

class RawSubscription {
 public:
  //! Runs on a DDS thread, once per sample; `cdr` is valid only during the call.
  using Callback = std::function<void(const RawMessage&)>;

  ~RawSubscription() {
    if (endpoint_) endpoint_->close();
  }

  const std::string& topic() const { return topic_; }     // ROS name, "/duo/left/odom"
  const std::string& type_name() const { return type_; }  // DDS name
  std::size_t publisher_count() const { return endpoint_->matches().count(); }
  bool wait_for_publishers(std::size_t n, std::chrono::milliseconds timeout) const {
    return endpoint_->matches().wait_for(n, timeout);
  }
  std::uint64_t received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  friend class Node;
  RawSubscription(std::string topic, std::string type, Callback callback)
      : topic_(std::move(topic)), type_(std::move(type)), callback_(std::move(callback)) {}

  ReaderEndpoint::SampleHandler sample_handler() {
    return [this](void* sample, const SampleMeta& meta) {
      const auto& raw = *static_cast<const RawSample*>(sample);
      {
        std::lock_guard lock(mutex_);
        ++received_;
      }
      if (callback_) callback_(RawMessage{raw.bytes, meta.source_time_ns});
    };
  }
  void attach(std::shared_ptr<ReaderEndpoint> endpoint) { endpoint_ = std::move(endpoint); }

  std::string topic_;
  std::string type_;
  Callback callback_;
  mutable std::mutex mutex_;
  std::uint64_t received_{0};
  std::shared_ptr<ReaderEndpoint> endpoint_;
};

}  // namespace duo::services
