#pragma once
// Conversions between clocks and builtin_interfaces/Time, and the process's wall clock.

#include <chrono>

#include "builtin_interfaces/msg/Time.h"

namespace duo::services {

//! The test-only option that shifts a process's wall clock (docs/middleware.md, "A shifted
//! clock for tests"): a number of milliseconds, e.g. DUO_TEST_CLOCK_SHIFT_MS=50.
inline constexpr const char* kClockShiftVariable = "DUO_TEST_CLOCK_SHIFT_MS";
inline constexpr double kMaxClockShiftMs = 3'600'000;  // an hour either way

//! `text` as a shift: a finite number of milliseconds within +-kMaxClockShiftMs (decimals
//! allowed). Throws std::invalid_argument naming the variable and the text.
std::chrono::nanoseconds parse_clock_shift(const char* text);
//! The shift of this process, read from the environment once (zero when unset or empty).
//! Throws std::invalid_argument on a bad value (every Node checks it when it is created, so a
//! bad value fails the program at its start, exit 2).
std::chrono::nanoseconds clock_shift();

//! The process's wall clock: std::chrono::system_clock shifted by clock_shift(). Everything
//! that stamps a message or compares against a plan's start time reads this one.
std::chrono::system_clock::time_point wall_clock_now();
//! wall_clock_now() in seconds since the epoch.
double wall_seconds();

//! Wall-clock now (wall_clock_now()) as a ROS 2 time stamp (as rclcpp's system clock).
builtin_interfaces::msg::Time now_stamp();
builtin_interfaces::msg::Time to_stamp(std::chrono::system_clock::time_point t);
std::chrono::system_clock::time_point from_stamp(const builtin_interfaces::msg::Time& t);
double to_seconds(const builtin_interfaces::msg::Time& t);
builtin_interfaces::msg::Time stamp_from_seconds(double s);

}  // namespace duo::services
