#pragma once
// The statistics of `duo topic hz` and `duo topic bw`, DDS-free: windows of arrival times (and
// sizes) and the lines ros2 topic hz / bw print from them. The subscription that feeds them is
// in cmd_topic_rate.cpp.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace duo::cli::graph {

//! What `ros2 topic hz` computes over its window of arrival periods.
struct RateStats {
  double rate{0};         // 1 / mean period [Hz]
  double min_s{0};        // shortest period [s]
  double max_s{0};        // longest period [s]
  double std_dev_s{0};    // population standard deviation of the periods [s]
  std::size_t window{0};  // messages the periods span (periods + 1), as ros2 prints it
};

//! The last `periods` arrival periods (ros2's --window; at least 1).
class RateWindow {
 public:
  explicit RateWindow(std::size_t periods);
  //! One arrival, on a steady clock; arrivals come in order.
  void add(std::chrono::nanoseconds arrival);
  //! nullopt before the second arrival (no period yet).
  std::optional<RateStats> stats() const;
  std::uint64_t arrivals() const { return arrivals_; }

 private:
  std::size_t periods_;
  std::deque<std::chrono::nanoseconds> periods_ns_;
  std::optional<std::chrono::nanoseconds> last_;
  std::uint64_t arrivals_{0};
};

//! "average rate: 100.012\n\tmin: 0.009s max: 0.011s std dev: 0.00031s window: 101\n", the
//! format of ros2 topic hz (Humble).
std::string format_rate(const RateStats& stats);

//! What `ros2 topic bw` computes over its window of messages.
struct BandwidthStats {
  double bytes_per_s{0};  // the window's bytes over the time since its first arrival
  double mean_bytes{0};
  std::size_t min_bytes{0};
  std::size_t max_bytes{0};
  std::size_t messages{0};
};

//! The last `messages` arrivals and their sizes (ros2's --window; at least 1).
class BandwidthWindow {
 public:
  explicit BandwidthWindow(std::size_t messages);
  void add(std::chrono::nanoseconds arrival, std::size_t bytes);
  //! At `now` (the same steady clock); nullopt while the window is empty or `now` is not after
  //! its first arrival.
  std::optional<BandwidthStats> stats(std::chrono::nanoseconds now) const;
  std::uint64_t arrivals() const { return arrivals_; }

 private:
  struct Arrival {
    std::chrono::nanoseconds at;
    std::size_t bytes;
  };
  std::size_t messages_;
  std::deque<Arrival> window_;
  std::uint64_t arrivals_{0};
};

//! "12.34 KB/s from 100 messages\n\tMessage size mean: 0.12 KB min: 0.12 KB max: 0.12 KB\n", as
//! ros2 topic bw (Humble) prints it: one unit for all four, chosen by the rate, 1000-based
//! (B below 1000 B/s, KB below 1000000 B/s, MB above), two decimals.
std::string format_bandwidth(const BandwidthStats& stats);

}  // namespace duo::cli::graph
