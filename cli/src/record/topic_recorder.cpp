#include "record/topic_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include "duo/common/log.hpp"
#include "duo/mission/ros2msg.hpp"

namespace duo::cli {

namespace {

constexpr auto kDiscoveryPeriod = std::chrono::milliseconds(100);
constexpr int kDepth = 100;  // samples a reader may queue before the recorder takes them

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

//! The QoS that matches every writer seen: reliable only when all of them are (a reliable
//! reader does not match a best-effort writer), transient local only when all of them are
//! (so a latched topic's last sample is recorded, yet a volatile writer still matches).
services::QosProfile reader_qos(const std::vector<services::GraphEndpoint>& writers) {
  bool reliable = true;
  bool transient_local = true;
  for (const auto& w : writers) {
    reliable = reliable && w.reliable;
    transient_local = transient_local && w.transient_local;
  }
  services::QosProfile q =
      reliable ? services::QosProfile::reliable(kDepth) : services::QosProfile::sensor(kDepth);
  if (transient_local) q.durability = services::QosProfile::Durability::kTransientLocal;
  return q;
}

}  // namespace

TopicRecorder::TopicRecorder(services::Node& node, std::filesystem::path file,
                             std::vector<std::string> topics)
    : node_(node), file_(std::move(file)) {
  for (const auto& t : topics) wanted_.push_back(node_.resolve(t));
  writer_.open(file_);
  discover();
  discovery_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!closed_) {
      stop_cv_.wait_for(lock, kDiscoveryPeriod, [this] { return closed_; });
      if (closed_) break;
      lock.unlock();
      discover();
      lock.lock();
    }
  });
}

TopicRecorder::~TopicRecorder() {
  try {
    close();
  } catch (const std::exception& e) {
    log::get("record")->error("{}", e.what());
  }
}

void TopicRecorder::discover() {
  std::map<std::string, std::vector<services::GraphEndpoint>> writers;  // by ROS topic
  for (const auto& e : node_.graph().endpoints) {
    if (!e.writer) continue;
    const std::string topic = services::dds_to_topic(e.topic);
    if (topic.empty()) continue;  // not a ROS topic (a service's request or reply)
    writers[topic].push_back(e);
  }
  for (const auto& [topic, ws] : writers) {
    if (!wanted_.empty() && std::find(wanted_.begin(), wanted_.end(), topic) == wanted_.end()) {
      continue;
    }
    {
      std::lock_guard lock(mutex_);
      if (closed_ || channels_.count(topic) != 0) continue;
    }
    subscribe(topic, ws);
  }
}

void TopicRecorder::subscribe(const std::string& topic,
                              const std::vector<services::GraphEndpoint>& writers) {
  auto log = log::get("record");
  const std::string dds_type = writers.front().type;
  for (const auto& w : writers) {
    if (w.type != dds_type) {
      log->warn("{}: writers of two types ({}, {}); recording {}", topic, dds_type, w.type,
                dds_type);
    }
  }
  const std::string ros_type = duo::mission::ros_type_name(dds_type);
  auto channel = std::make_unique<Channel>();
  channel->info = RecordedTopic{topic, ros_type, 0};
  Channel* c = channel.get();
  {
    std::lock_guard lock(mutex_);
    if (closed_ || channels_.count(topic) != 0) return;
    try {
      std::uint16_t schema = 0;
      if (const auto it = schemas_.find(ros_type); it != schemas_.end()) {
        schema = it->second;
      } else if (const auto* def = duo::mission::find_message_definition(dds_type)) {
        schema = writer_.add_schema(def->ros_name, "ros2msg", def->full_text);
        schemas_[ros_type] = schema;
      } else {
        log->warn("{}: type {} is not one of ours: recorded without a schema", topic, dds_type);
        schemas_[ros_type] = 0;
      }
      c->id = writer_.add_channel(topic, schema, "cdr");
    } catch (const std::runtime_error& e) {
      if (error_.empty()) error_ = e.what();
      return;
    }
    channels_[topic] = std::move(channel);
    order_.push_back(topic);
  }
  const auto qos = reader_qos(writers);
  log->info("recording {} [{}] ({})", topic, ros_type, qos.describe());
  // Subscribed outside the lock: its first samples may arrive (on_message) at once.
  auto sub = node_.create_raw_subscription(
      topic, dds_type, qos, [this, c](const services::RawMessage& m) { on_message(*c, m); });
  std::lock_guard lock(mutex_);
  c->subscription = std::move(sub);
}

void TopicRecorder::on_message(Channel& channel, const services::RawMessage& message) {
  const std::uint64_t log_time = now_ns();
  const std::uint64_t publish_time =
      message.source_time_ns > 0 ? static_cast<std::uint64_t>(message.source_time_ns) : log_time;
  std::lock_guard lock(mutex_);
  if (closed_ || !error_.empty()) return;
  try {
    writer_.write(channel.id, log_time, publish_time, message.cdr);
    ++channel.info.messages;
    ++messages_;
  } catch (const std::runtime_error& e) {
    error_ = e.what();
    log::get("record")->error("{}: the recording stopped here", error_);
  }
}

std::uint64_t TopicRecorder::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

std::vector<RecordedTopic> TopicRecorder::recorded() const {
  std::lock_guard lock(mutex_);
  std::vector<RecordedTopic> out;
  for (const auto& t : order_) out.push_back(channels_.at(t)->info);
  return out;
}

std::vector<std::string> TopicRecorder::missing() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& t : wanted_) {
    if (channels_.count(t) == 0) out.push_back(t);
  }
  return out;
}

void TopicRecorder::close() {
  {
    std::lock_guard lock(mutex_);
    if (closed_ && !writer_.is_open()) {
      if (!error_.empty()) throw std::runtime_error(error_);
      return;
    }
    closed_ = true;
  }
  stop_cv_.notify_all();
  if (discovery_.joinable()) discovery_.join();
  // The readers go first (each waits for a callback that is running), then the file is done.
  std::map<std::string, std::shared_ptr<services::RawSubscription>> subs;
  {
    std::lock_guard lock(mutex_);
    for (auto& [topic, c] : channels_) subs[topic] = std::move(c->subscription);
  }
  subs.clear();
  std::lock_guard lock(mutex_);
  try {
    writer_.close();
  } catch (const std::runtime_error& e) {
    if (error_.empty()) error_ = e.what();
  }
  if (!error_.empty()) throw std::runtime_error(error_);
}

}  // namespace duo::cli
