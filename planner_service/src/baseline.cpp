#include "duo/planner/baseline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "require.hpp"

namespace duo::planner {

void BaselineOptions::validate() const {
  internal::require_positive("baseline", "half_separation_start", half_separation_start);
  internal::require_positive("baseline", "half_separation_goal", half_separation_goal);
  internal::require_positive("baseline", "separation_max", separation_max);
  if (!(circle_pad >= 0)) throw std::invalid_argument("baseline: circle_pad must be >= 0");
  if (!(offset_slope > 0)) throw std::invalid_argument("baseline: offset_slope must be positive");
}

BaselineOffsets baseline_offsets(const core::Pose2& c, double l,
                                 const std::vector<core::Circle>& circles, double pad) {
  const core::Vec2 t(std::cos(c.phi), std::sin(c.phi));
  const core::Vec2 n(-t.y(), t.x());  // +90 degrees: the left robot's side
  BaselineOffsets out{l, -l, false};  // P3, P4 of Eq. 1
  for (const core::Circle& circle : circles) {
    const core::Vec2 rel = circle.center - c.position();
    const double r = circle.radius + pad;
    const double along = rel.dot(t);   // distance from the centre to the normal line
    const double across = rel.dot(n);  // where the centre projects onto the normal line
    // C_circle: the normal line cuts this circle, and the cut lies within reach of the
    // duo's usual span (the point is on or near the circle).
    if (std::abs(along) >= r || rel.norm() > r + l) continue;
    const double half_chord = std::sqrt(r * r - along * along);
    out.left = std::max(out.left, across + half_chord);  // P1 or P2, whichever is outer
    out.right = std::min(out.right, across - half_chord);
    out.on_circle = true;
  }
  return out;
}

DuoPath build_baseline(const std::vector<core::Pose2>& centerline,
                       const std::vector<core::Circle>& circles, const BaselineOptions& options) {
  options.validate();
  DuoPath out;
  const std::size_t n = centerline.size();
  std::vector<double> left(n), right(n), arc(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Pose2& c = centerline[i];
    const double f = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    const double l = (1.0 - f) * options.half_separation_start + f * options.half_separation_goal;
    const BaselineOffsets o = baseline_offsets(c, l, circles, options.circle_pad);
    left[i] = o.left;
    right[i] = o.right;
    if (i > 0) arc[i] = arc[i - 1] + (c.position() - centerline[i - 1].position()).norm();
  }
  // Eqs. 1-3 switch abruptly between C_free and C_circle, which would make the robots jump
  // sideways by the circle's width in one step. Widen early and narrow late instead: each
  // offset becomes the largest of its neighbours' minus `offset_slope` per metre of
  // centerline between them (a dilation, so every circle stays spanned).
  auto dilate = [&](std::vector<double>& o, double sign) {
    std::vector<double> src = o;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        const double v = sign * src[j] - options.offset_slope * std::abs(arc[i] - arc[j]);
        if (v > sign * o[i]) o[i] = sign * v;
      }
    }
  };
  dilate(left, 1.0);
  dilate(right, -1.0);
  out.left.reserve(n);
  out.right.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Pose2& c = centerline[i];
    double ol = left[i], orr = right[i];
    if (ol - orr > options.separation_max) {
      const double mid = 0.5 * (ol + orr);
      ol = mid + 0.5 * options.separation_max;
      orr = mid - 0.5 * options.separation_max;
    }
    const core::Vec2 nrm(-std::sin(c.phi), std::cos(c.phi));
    const core::Vec2 pl = c.position() + ol * nrm;
    const core::Vec2 pr = c.position() + orr * nrm;
    out.left.emplace_back(pl.x(), pl.y(), c.phi);
    out.right.emplace_back(pr.x(), pr.y(), c.phi);
  }
  // Where a robot's offset path still crosses a circle (a turn swings it over one the normal
  // line never cut), push the point radially out to the circle's padded edge: the robot
  // goes round the object instead of over it, so the optimiser starts on the right side.
  for (RobotPath* p : {&out.left, &out.right}) {
    for (State& st : *p) {
      for (const core::Circle& circle : circles) {
        const core::Vec2 v = st.head<2>() - circle.center;
        const double r = circle.radius + options.circle_pad;
        if (v.norm() < r && v.norm() > 1e-9) st.head<2>() = circle.center + v * (r / v.norm());
      }
    }
  }
  return out;
}

}  // namespace duo::planner
