#pragma once
// `duo topic delay`'s DDS-free half: where a type keeps its stamp, and ros2 topic delay's
// statistics over a window of ages (receive time minus stamp) and the lines it prints.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "duo/message/schema.hpp"
#include "duo/message/value.hpp"

namespace duo::message {

//! The field path of a type's stamp: {"header", "stamp"} for a std_msgs/Header `header` (what
//! ros2 topic delay reads), else {"stamp"} for a top-level builtin_interfaces/Time `stamp` (our
//! duo_msgs status types); nullopt when it has neither.
std::optional<std::vector<std::string>> stamp_path(const Schema& schema);
//! The time at `path` in `message` [ns since the epoch].
std::int64_t stamp_ns(const Value& message, const std::vector<std::string>& path);

//! What ros2 topic delay prints once a second.
struct DelayStats {
  double mean_s{0};
  double min_s{0};
  double max_s{0};
  double std_dev_s{0};  // population standard deviation
  std::size_t window{0};
};

//! The last `size` ages, as ros2 topic delay's ROSTopicDelay keeps them: the first message only
//! starts the window (ros2 does not count it), and a receive time before that start resets it.
class DelayWindow {
 public:
  explicit DelayWindow(std::size_t size);
  void add(std::int64_t received_ns, std::int64_t stamp_ns);
  //! nullopt while the window is empty.
  std::optional<DelayStats> stats() const;
  std::uint64_t counted() const { return counted_; }  // ages added since the start

 private:
  std::size_t size_;
  std::optional<std::int64_t> start_ns_;
  std::deque<std::int64_t> ages_ns_;
  std::uint64_t counted_{0};
};

//! "average delay: 0.002\n\tmin: 0.001s max: 0.004s std dev: 0.00050s window: 10\n" (Humble).
std::string format_delay(const DelayStats& stats);

}  // namespace duo::message
