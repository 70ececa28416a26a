#include "duo/services/time.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "duo/common/input.hpp"

namespace duo::services {
namespace {

std::chrono::nanoseconds read_clock_shift() {
  const char* text = std::getenv(kClockShiftVariable);
  if (text == nullptr || *text == '\0') return std::chrono::nanoseconds(0);
  return parse_clock_shift(text);
}

}  // namespace

std::chrono::nanoseconds parse_clock_shift(const char* text) {
  const std::string raw = text ? text : "";
  char* end = nullptr;
  errno = 0;
  const double ms = std::strtod(raw.c_str(), &end);
  if (raw.empty() || end != raw.c_str() + raw.size() || !std::isfinite(ms) ||
      std::fabs(ms) > kMaxClockShiftMs) {
    throw std::invalid_argument(
        std::string(kClockShiftVariable) + "='" + input::printable(raw, 40) +
        "': expected a number of milliseconds in [-" + input::number(kMaxClockShiftMs) + ", " +
        input::number(kMaxClockShiftMs) + "] (a test-only option)");
  }
  return std::chrono::nanoseconds(std::llround(ms * 1e6));
}

std::chrono::nanoseconds clock_shift() {
  // Read once; a bad value throws here again on every call (it is never silently zero).
  static const std::chrono::nanoseconds shift = read_clock_shift();
  return shift;
}

std::chrono::system_clock::time_point wall_clock_now() {
  return std::chrono::system_clock::now() +
         std::chrono::duration_cast<std::chrono::system_clock::duration>(clock_shift());
}

double wall_seconds() {
  return std::chrono::duration<double>(wall_clock_now().time_since_epoch()).count();
}

builtin_interfaces::msg::Time to_stamp(std::chrono::system_clock::time_point t) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch());
  builtin_interfaces::msg::Time stamp;
  stamp.sec(static_cast<int32_t>(ns.count() / 1'000'000'000));
  stamp.nanosec(static_cast<uint32_t>(ns.count() % 1'000'000'000));
  return stamp;
}

builtin_interfaces::msg::Time now_stamp() { return to_stamp(wall_clock_now()); }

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
