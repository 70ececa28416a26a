#pragma once
// A lab-8-like plan trajectory for tests and benchmarks: a figure eight (lemniscate of
// Gerono) in the 5 x 3.5 m lab, sampled every 0.2 s like the planner's output, with a smooth
// start and stop, speed <= 0.22 m/s and the heading along the motion (plan.md check 8).

#include <algorithm>
#include <cmath>
#include <vector>

#include "duo/controller/reference.hpp"

namespace duo::controller::testing {

struct FigureEight {
  double cx{2.5}, cy{1.75};  // centre [m]
  double a{1.6}, b{1.0};     // half width, height [m]
  double cruise{0.115};      // d theta / dt at cruise [rad/s]
  double ramp{3.0};          // [s] to reach cruise speed and to stop
  int laps{1};
  bool backwards{false};  // drive it in reverse (heading opposite the motion)
  double step_time{0.2};
  double y_offset{0.0};  // shift (the second robot of a duo)
};

inline std::vector<PlanPoint> figure_eight(const FigureEight& f) {
  const double total_theta = 2.0 * M_PI * f.laps;
  // theta' ramps up smoothly (1 - cos) over `ramp`, cruises, and ramps down.
  const double ramp_theta = 0.5 * f.cruise * f.ramp;
  const double cruise_time = (total_theta - 2.0 * ramp_theta) / f.cruise;
  const double duration = 2.0 * f.ramp + cruise_time;
  const auto theta_at = [&](double t) {
    const double w = M_PI / f.ramp;
    if (t <= f.ramp) return 0.5 * f.cruise * (t - std::sin(w * t) / w);
    if (t <= f.ramp + cruise_time) return ramp_theta + f.cruise * (t - f.ramp);
    const double u = std::min(t - f.ramp - cruise_time, f.ramp);
    return ramp_theta + f.cruise * cruise_time + 0.5 * f.cruise * (u + std::sin(w * u) / w);
  };
  std::vector<PlanPoint> out;
  const int n = static_cast<int>(std::ceil(duration / f.step_time));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(i * f.step_time, duration);
    const double th = theta_at(t);
    const double dx = f.a * std::cos(th), dy = f.b * std::cos(2.0 * th);
    double phi = std::atan2(dy, dx);
    if (f.backwards) phi = wrap_angle(phi + M_PI);
    out.push_back({i * f.step_time, f.cx + f.a * std::sin(th),
                   f.cy + f.y_offset + 0.5 * f.b * std::sin(2.0 * th), phi});
  }
  return out;
}

}  // namespace duo::controller::testing
