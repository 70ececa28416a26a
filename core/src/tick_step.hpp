#pragma once
// The axis ticks of every picture of core_io (plot.cpp's maps, chart.cpp's charts).

#include <cmath>

namespace duo::core::internal {

//! A tick step of 1, 2 or 5 times a power of ten giving about `target` ticks over `span`.
inline double nice_step(double span, int target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

}  // namespace duo::core::internal
