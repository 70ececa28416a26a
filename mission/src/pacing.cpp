#include "duo/mission/pacing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace duo::mission {
namespace {

// How far the faster wheel's rim moves over step k of one robot: the step's length plus
// what its turn adds on the outer side (the most either wheel can need, whatever the plan's
// heading does with it).
double rim_travel(const core::Trajectory& t, std::size_t k, double half_track) {
  const auto& a = t[k];
  const auto& b = t[k + 1];
  const double turn = std::abs(std::remainder(b.phi - a.phi, 2 * std::numbers::pi));
  return std::hypot(b.x - a.x, b.y - a.y) + half_track * turn;
}

}  // namespace

PacedPlan pace(const core::Plan& plan, const PacingLimits& limits) {
  PacedPlan out{plan, 0, 0, 0};
  const std::size_t n = plan.left.size();
  if (n < 2 || plan.right.size() != n || !(plan.step_time > 0)) return out;
  out.planned_s = out.paced_s = plan.left.back().t - plan.left.front().t;

  // Per step: the faster wheel's travel over both robots, and the rim speed the step may be
  // driven at: the wheels' limit, never faster than the plan's own clock.
  std::vector<double> travel(n - 1), cap(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    travel[k] = std::max(rim_travel(plan.left, k, limits.half_track),
                         rim_travel(plan.right, k, limits.half_track));
    cap[k] = std::min(limits.wheel_speed, travel[k] / (plan.left[k + 1].t - plan.left[k].t));
  }
  // The rim speed the acceleration allows at each point, from rest at the first to rest at the
  // last (a forward and a backward pass: v^2 grows by at most 2 a s over s of travel).
  std::vector<double> reach(n, limits.wheel_speed);
  reach.front() = reach.back() = 0.0;
  const double a2 = 2 * limits.wheel_acceleration;
  for (std::size_t i = 1; i < n; ++i)
    reach[i] = std::min(reach[i], std::sqrt(reach[i - 1] * reach[i - 1] + a2 * travel[i - 1]));
  for (std::size_t i = n - 1; i-- > 0;)
    reach[i] = std::min(reach[i], std::sqrt(reach[i + 1] * reach[i + 1] + a2 * travel[i]));

  double t = plan.left.front().t;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double planned = plan.left[k + 1].t - plan.left[k].t;
    // A step with no travel (both robots standing) keeps the plan's time; one whose ends are
    // both at rest (a plan of one step) is a triangle of the acceleration.
    double dt = planned;
    if (travel[k] > 0) {
      const double speed = std::min(cap[k], 0.5 * (reach[k] + reach[k + 1]));
      dt = speed > 0 ? travel[k] / speed : 2 * std::sqrt(travel[k] / limits.wheel_acceleration);
    }
    if (dt > planned * (1 + 1e-9)) {
      ++out.slowed_steps;
    } else {
      dt = planned;
    }
    t += dt;
    out.plan.left[k + 1].t = out.plan.right[k + 1].t = t;
  }
  out.paced_s = t - plan.left.front().t;
  return out;
}

}  // namespace duo::mission
