#pragma once
// Records topics of the DDS domain to an MCAP file (docs/middleware.md, "Recording"): each
// message as its CDR bytes, as on the wire, with its type's ROS 2 definition as the channel's
// schema, its log time (when it arrived here) and publish time (the writer's source timestamp).
// Used by `duo record` and by `duo mission run` (which records every topic it hears).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "duo/mission/mcap_writer.hpp"
#include "duo/services/node.hpp"

namespace duo::cli {

struct RecordedTopic {
  std::string topic;  // ROS name, "/duo/left/odom"
  std::string type;   // ROS type name, "nav_msgs/msg/Odometry"
  std::uint64_t messages{0};
};

class TopicRecorder {
 public:
  //! Opens `file` (throws std::runtime_error naming it when it cannot) and records `topics`
  //! (names resolved against the node's namespace; std::invalid_argument for a bad name) or,
  //! when empty, every topic with a writer on the domain, each added as discovery shows it.
  //! A topic is subscribed once discovery tells its type (a writer of it is seen); until then
  //! it is "missing". Discovery is polled every 100 ms on a thread of the recorder.
  TopicRecorder(services::Node& node, std::filesystem::path file,
                std::vector<std::string> topics = {});
  //! Closes (errors are logged, not thrown: call close() to see them).
  ~TopicRecorder();
  TopicRecorder(const TopicRecorder&) = delete;
  TopicRecorder& operator=(const TopicRecorder&) = delete;

  const std::filesystem::path& file() const { return file_; }
  //! Messages written so far, all topics.
  std::uint64_t messages() const;
  //! The topics subscribed so far, in the order they were, with their message counts.
  std::vector<RecordedTopic> recorded() const;
  //! The asked-for topics whose type has not appeared (always empty when recording all).
  std::vector<std::string> missing() const;

  //! Stops recording and finishes the file (summary, footer). Throws std::runtime_error naming
  //! the file when writing failed, now or during the recording (a full disk: the recording
  //! stopped there). Idempotent.
  void close();

 private:
  struct Channel {
    RecordedTopic info;
    std::uint16_t id{0};
    std::shared_ptr<services::RawSubscription> subscription;
  };

  void discover();  // subscribes the topics whose type discovery now knows
  void subscribe(const std::string& topic, const std::vector<services::GraphEndpoint>& writers);
  void on_message(Channel& channel, const services::RawMessage& message);

  services::Node& node_;
  std::filesystem::path file_;
  std::vector<std::string> wanted_;  // resolved names; empty: every topic
  mutable std::mutex mutex_;         // guards what follows
  duo::mission::McapWriter writer_;
  std::map<std::string, std::uint16_t> schemas_;              // ROS type name -> schema id
  std::map<std::string, std::unique_ptr<Channel>> channels_;  // by topic
  std::vector<std::string> order_;                            // topics, as subscribed
  std::uint64_t messages_{0};
  std::string error_;  // the first write error
  bool closed_{false};
  std::condition_variable stop_cv_;
  std::thread discovery_;
};

}  // namespace duo::cli
