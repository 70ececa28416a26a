#include "duo/message/delay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace duo::message {

namespace {
bool is_time(const Field* f) {
  return f && f->shape == Field::Shape::kSingle && f->nested &&
         f->nested->ros_name == "builtin_interfaces/msg/Time";
}
}  // namespace

std::optional<std::vector<std::string>> stamp_path(const Schema& schema) {
  const Field* header = schema.field("header");
  if (header && header->shape == Field::Shape::kSingle && header->nested &&
      header->nested->ros_name == "std_msgs/msg/Header") {
    return std::vector<std::string>{"header", "stamp"};
  }
  if (is_time(schema.field("stamp"))) return std::vector<std::string>{"stamp"};
  return std::nullopt;
}

std::int64_t stamp_ns(const Value& message, const std::vector<std::string>& path) {
  const Value* v = &message;
  for (const auto& name : path) v = v->field(name);
  const auto sec = std::get<std::int64_t>(v->field("sec")->data);
  const auto nanosec = std::get<std::uint64_t>(v->field("nanosec")->data);
  return sec * 1'000'000'000 + static_cast<std::int64_t>(nanosec);
}

DelayWindow::DelayWindow(std::size_t size) : size_(std::max<std::size_t>(size, 1)) {}

void DelayWindow::add(std::int64_t received_ns, std::int64_t stamp) {
  if (!start_ns_ || *start_ns_ > received_ns) {
    start_ns_ = received_ns;
    ages_ns_.clear();
    return;
  }
  ages_ns_.push_back(received_ns - stamp);
  ++counted_;
  if (ages_ns_.size() > size_) ages_ns_.pop_front();
}

std::optional<DelayStats> DelayWindow::stats() const {
  if (ages_ns_.empty()) return std::nullopt;
  const auto n = static_cast<double>(ages_ns_.size());
  double sum = 0;
  for (const auto a : ages_ns_) sum += static_cast<double>(a);
  const double mean = sum / n;
  double squares = 0;
  for (const auto a : ages_ns_)
    squares += (static_cast<double>(a) - mean) * (static_cast<double>(a) - mean);
  const auto [lo, hi] = std::minmax_element(ages_ns_.begin(), ages_ns_.end());
  return DelayStats{mean * 1e-9, static_cast<double>(*lo) * 1e-9, static_cast<double>(*hi) * 1e-9,
                    std::sqrt(squares / n) * 1e-9, ages_ns_.size()};
}

std::string format_delay(const DelayStats& s) {
  return fmt::format(
      "average delay: {:.3f}\n\tmin: {:.3f}s max: {:.3f}s std dev: {:.5f}s window: {}\n", s.mean_s,
      s.min_s, s.max_s, s.std_dev_s, s.window);
}

}  // namespace duo::message
