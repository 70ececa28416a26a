#pragma once
// One revolution of an LDS-01 laser scanner as the driver hands it on: what the scanner
// measured, in its own frame, with the instant of every reading. Shared by the driver, the
// emulated scanner, the scan matcher and the localiser.
//
// The angle convention (docs/localization.md): the LDS-01 turns clockwise seen from above;
// reading i (i = 0..359, the order the bytes arrive in) points i degrees clockwise from the
// scanner's forward axis, so at angle -i degrees in the scanner frame (x forward, y left,
// counter-clockwise positive, as REP 103). Reading 0 is the first of a revolution.

#include <array>
#include <cstdint>
#include <numbers>

namespace duo::localizer {

inline constexpr int kReadingsPerRevolution = 360;
inline constexpr double kMinRange = 0.12;  // [m] below this a reading is no return
inline constexpr double kMaxRange = 3.5;   // [m] above this a reading is no return

struct Reading {
  double range{0.0};           // [m]; 0: no return (the scanner's 0, or a missing packet)
  std::uint16_t intensity{0};  // the scanner's own unit
};

struct Revolution {
  std::array<Reading, kReadingsPerRevolution> readings{};
  double start_time{0.0};  // [s] on the host's clock (seconds since the epoch): reading 0
  double period{0.2};      // [s] of this revolution (from the motor speed it reports)
  double rpm{300.0};       // as the scanner reported it
  int missing_packets{0};  // packets of this revolution never received (their readings 0)

  //! The instant of reading i [s], readings spread evenly over the revolution.
  double reading_time(int i) const { return start_time + period * i / kReadingsPerRevolution; }
  double end_time() const { return reading_time(kReadingsPerRevolution - 1); }
  //! The direction of reading i in the scanner frame [rad], counter-clockwise from forward.
  static double angle(int i) { return -i * std::numbers::pi / 180.0; }
  //! A reading the matcher may use: a return inside the scanner's range.
  static bool valid(double range) { return range >= kMinRange && range <= kMaxRange; }
};

}  // namespace duo::localizer
