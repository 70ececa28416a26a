#include "graph/topic_stats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace duo::cli::graph {

RateWindow::RateWindow(std::size_t periods) : periods_(std::max<std::size_t>(periods, 1)) {}

void RateWindow::add(std::chrono::nanoseconds arrival) {
  ++arrivals_;
  if (last_) {
    periods_ns_.push_back(arrival - *last_);
    if (periods_ns_.size() > periods_) periods_ns_.pop_front();
  }
  last_ = arrival;
}

std::optional<RateStats> RateWindow::stats() const {
  if (periods_ns_.empty()) return std::nullopt;
  const auto n = static_cast<double>(periods_ns_.size());
  double sum = 0;
  double lo = 0;
  double hi = 0;
  bool first = true;
  for (const auto p : periods_ns_) {
    const double s = std::chrono::duration<double>(p).count();
    sum += s;
    lo = first ? s : std::min(lo, s);
    hi = first ? s : std::max(hi, s);
    first = false;
  }
  const double mean = sum / n;
  double squares = 0;
  for (const auto p : periods_ns_) {
    const double d = std::chrono::duration<double>(p).count() - mean;
    squares += d * d;
  }
  return RateStats{mean > 0 ? 1.0 / mean : 0.0, lo, hi, std::sqrt(squares / n),
                   periods_ns_.size() + 1};
}

std::string format_rate(const RateStats& s) {
  return fmt::format(
      "average rate: {:.3f}\n\tmin: {:.3f}s max: {:.3f}s std dev: {:.5f}s window: {}\n", s.rate,
      s.min_s, s.max_s, s.std_dev_s, s.window);
}

BandwidthWindow::BandwidthWindow(std::size_t messages)
    : messages_(std::max<std::size_t>(messages, 1)) {}

void BandwidthWindow::add(std::chrono::nanoseconds arrival, std::size_t bytes) {
  ++arrivals_;
  window_.push_back({arrival, bytes});
  if (window_.size() > messages_) window_.pop_front();
}

std::optional<BandwidthStats> BandwidthWindow::stats(std::chrono::nanoseconds now) const {
  if (window_.empty() || now <= window_.front().at) return std::nullopt;
  std::size_t total = 0;
  std::size_t lo = window_.front().bytes;
  std::size_t hi = lo;
  for (const auto& a : window_) {
    total += a.bytes;
    lo = std::min(lo, a.bytes);
    hi = std::max(hi, a.bytes);
  }
  const double span = std::chrono::duration<double>(now - window_.front().at).count();
  return BandwidthStats{static_cast<double>(total) / span,
                        static_cast<double>(total) / static_cast<double>(window_.size()), lo, hi,
                        window_.size()};
}

std::string format_bandwidth(const BandwidthStats& s) {
  double scale = 1;
  const char* unit = "B";
  if (s.bytes_per_s >= 1e6) {
    scale = 1e6;
    unit = "MB";
  } else if (s.bytes_per_s >= 1e3) {
    scale = 1e3;
    unit = "KB";
  }
  return fmt::format(
      "{:.2f} {}/s from {} messages\n\tMessage size mean: {:.2f} {} min: {:.2f} {} max: {:.2f} "
      "{}\n",
      s.bytes_per_s / scale, unit, s.messages, s.mean_bytes / scale, unit,
      static_cast<double>(s.min_bytes) / scale, unit, static_cast<double>(s.max_bytes) / scale,
      unit);
}

}  // namespace duo::cli::graph
