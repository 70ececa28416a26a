#include "duo/services/time.hpp"

#include <cmath>

namespace duo::services {

builtin_interfaces::msg::Time to_stamp(std::chrono::system_clock::time_point t) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch());
  builtin_interfaces::msg::Time stamp;
  stamp.sec(static_cast<int32_t>(ns.count() / 1'000'000'000));
  stamp.nanosec(static_cast<uint32_t>(ns.count() % 1'000'000'000));
  return stamp;
}

builtin_interfaces::msg::Time now_stamp() { return to_stamp(std::chrono::system_clock::now()); }

std::chrono::system_clock::time_point from_stamp(const builtin_interfaces::msg::Time& t) {
  return std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(
          std::chrono::seconds(t.sec()) + std::chrono::nanoseconds(t.nanosec())));
}

double to_seconds(const builtin_interfaces::msg::Time& t) {
  return static_cast<double>(t.sec()) + 1e-9 * static_cast<double>(t.nanosec());
}

builtin_interfaces::msg::Time stamp_from_seconds(double s) {
  builtin_interfaces::msg::Time stamp;
  const double whole = std::floor(s);
  stamp.sec(static_cast<int32_t>(whole));
  stamp.nanosec(static_cast<uint32_t>(std::llround((s - whole) * 1e9) % 1'000'000'000));
  return stamp;
}

}  // namespace duo::services
