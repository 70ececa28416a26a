#pragma once
// A typed writer on one topic.

#include <chrono>
#include <memory>
#include <string>

#include "duo/services/endpoint.hpp"

namespace duo::services {

template <typename T>
class Publisher {
 public:
  Publisher(std::string topic, std::shared_ptr<WriterEndpoint> endpoint)
      : topic_(std::move(topic)), endpoint_(std::move(endpoint)) {}

  //! Publishes one message; false when DDS refused it (already logged).
  bool publish(const T& message) { return endpoint_->write(&message); }
  //! The ROS name, e.g. "/duo/left/odom".
  const std::string& topic() const { return topic_; }
  std::size_t subscriber_count() const { return endpoint_->matches().count(); }
  bool wait_for_subscribers(std::size_t n, std::chrono::milliseconds timeout) const {
    return endpoint_->matches().wait_for(n, timeout);
  }
  //! Blocks until every reliable reader has acknowledged what was published (or the timeout).
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return endpoint_->wait_for_acknowledgments(timeout);
  }

 private:
  std::string topic_;
  std::shared_ptr<WriterEndpoint> endpoint_;
};

}  // namespace duo::services
