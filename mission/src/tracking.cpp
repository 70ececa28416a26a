#include "duo/mission/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace duo::mission {
namespace {

// The pose at `stamp`, linear between the two poses around it (held at the ends).
PoseSample pose_at(const std::vector<PoseSample>& poses, double stamp) {
  const auto after = std::lower_bound(poses.begin(), poses.end(), stamp,
                                      [](const PoseSample& p, double s) { return p.stamp < s; });
  if (after == poses.begin()) return poses.front();
  if (after == poses.end()) return poses.back();
  const PoseSample& a = *(after - 1);
  const PoseSample& b = *after;
  const double span = b.stamp - a.stamp;
  const double u = span > 0 ? (stamp - a.stamp) / span : 0.0;
  PoseSample p;
  p.stamp = stamp;
  p.x = a.x + u * (b.x - a.x);
  p.y = a.y + u * (b.y - a.y);
  p.phi = a.phi + u * std::remainder(b.phi - a.phi, 2 * std::numbers::pi);
  return p;
}

}  // namespace

Eigen::Vector2d reference_position(const core::Trajectory& plan, double t) {
  if (t <= plan.front().t) return {plan.front().x, plan.front().y};
  if (t >= plan.back().t) return {plan.back().x, plan.back().y};
  const auto after =
      std::lower_bound(plan.begin(), plan.end(), t,
                       [](const core::TrajectoryPoint& p, double time) { return p.t < time; });
  const core::TrajectoryPoint& a = *(after - 1);
  const core::TrajectoryPoint& b = *after;
  const double u = (t - a.t) / (b.t - a.t);
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
}

RobotTrack track(const std::vector<PoseSample>& poses, const core::Trajectory& plan,
                 double start_time, double until) {
  RobotTrack out;
  if (plan.empty()) return out;
  double sum_sq = 0;
  for (const PoseSample& p : poses) {
    const double t = p.stamp - start_time;
    if (t < 0 || t > until) continue;
    const Eigen::Vector2d ref = reference_position(plan, t);
    const double e = std::hypot(p.x - ref.x(), p.y - ref.y());
    out.driven.push_back(p);
    out.errors.push_back({t, e});
    sum_sq += e * e;
    out.summary.max_m = std::max(out.summary.max_m, e);
  }
  if (!out.errors.empty()) {
    out.summary.rms_m = std::sqrt(sum_sq / static_cast<double>(out.errors.size()));
  }
  return out;
}

core::Plan driven_plan(const core::Plan& reference, const RobotTrack& left, const RobotTrack& right,
                       double step) {
  core::Plan p = reference;
  p.left.clear();
  p.right.clear();
  if (left.driven.empty() || right.driven.empty() || !(step > 0)) return p;
  // A pose's plan time is its stamp less the plan's start; its error sample carries both.
  const double start = left.driven.front().stamp - left.errors.front().t;
  const double from = std::max(left.errors.front().t, right.errors.front().t);
  const double to = std::min(left.errors.back().t, right.errors.back().t);
  for (double t = from; t <= to + 1e-9; t += step) {
    const PoseSample l = pose_at(left.driven, start + t);
    const PoseSample r = pose_at(right.driven, start + t);
    p.left.push_back({t, l.x, l.y, l.phi});
    p.right.push_back({t, r.x, r.y, r.phi});
  }
  return p;
}

}  // namespace duo::mission
