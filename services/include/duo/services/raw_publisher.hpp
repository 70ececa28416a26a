#pragma once
// A raw ("generic") writer, as rosbag2's generic publisher: it sends payloads already serialized
// (the 4-byte CDR encapsulation header, then the CDR body) on a topic whose type is known only
// by its DDS name. What `duo topic pub` needs for a type it knows by name; typed code uses
// Publisher<T>.

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "duo/services/endpoint.hpp"

namespace duo::services {

class Node;

class RawPublisher {
 public:
  //! Sends one sample: `cdr` exactly as it goes on the wire (what a RawSubscription receives).
  //! False when DDS refused it (already logged).
  bool write(std::span<const std::uint8_t> cdr);

  const std::string& topic() const { return topic_; }     // ROS name, "/duo/left/wheel_torque"
  const std::string& type_name() const { return type_; }  // DDS name
  std::size_t subscriber_count() const { return endpoint_->matches().count(); }
  bool wait_for_subscribers(std::size_t n, std::chrono::milliseconds timeout) const {
    return endpoint_->matches().wait_for(n, timeout);
  }
  //! Blocks until every reliable reader has acknowledged what was written (or the timeout).
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return endpoint_->wait_for_acknowledgments(timeout);
  }

 private:
  friend class Node;
  RawPublisher(std::string topic, std::string type, std::shared_ptr<WriterEndpoint> endpoint)
      : topic_(std::move(topic)), type_(std::move(type)), endpoint_(std::move(endpoint)) {}

  std::string topic_;
  std::string type_;
  std::shared_ptr<WriterEndpoint> endpoint_;
};

}  // namespace duo::services
