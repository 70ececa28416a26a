#include "duo/controller/reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace duo::controller {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

std::vector<double> unwrap_headings(const std::vector<double>& phi) {
  std::vector<double> out(phi.size());
  for (std::size_t i = 0; i < phi.size(); ++i) {
    out[i] = i == 0 ? phi[0] : out[i - 1] + wrap_angle(phi[i] - phi[i - 1]);
  }
  return out;
}

std::vector<PlanPoint> headings_along_motion(std::vector<PlanPoint> points) {
  const std::vector<PlanPoint> plan = points;
  const std::size_t n = plan.size();
  for (std::size_t i = 0; i < n; ++i) {
    // The steps around point i, each turned to point within 90 degrees of the plan's heading
    // (a step the plan backs up along counts reversed), averaged by their lengths: the steps
    // into and out of it, and further ones on both sides while they add up to less than
    // kAlongMotionChord (a slow plan), up to kMotionWindow on each side.
    double moved = 0, offset_sum = 0;
    const auto add = [&](std::size_t from) {
      const double dx = plan[from + 1].x - plan[from].x, dy = plan[from + 1].y - plan[from].y;
      const double length = std::hypot(dx, dy);
      if (length == 0.0) return;
      double offset = wrap_angle(std::atan2(dy, dx) - plan[i].phi);
      if (std::abs(offset) > std::numbers::pi / 2) offset = wrap_angle(offset + std::numbers::pi);
      moved += length;
      offset_sum += length * offset;
    };
    for (std::size_t j = 1; j <= kMotionWindow && moved < kAlongMotionChord; ++j) {
      if (i >= j) add(i - j);         // the step into point i - j + 1
      if (i + j < n) add(i + j - 1);  // the step out of point i + j - 1
    }
    const double weight =
        std::clamp((moved - kTurnInPlaceChord) / (kAlongMotionChord - kTurnInPlaceChord), 0.0, 1.0);
    if (weight > 0.0) points[i].phi = wrap_angle(plan[i].phi + weight * offset_sum / moved);
  }
  return points;
}

namespace {
std::vector<double> column(const std::vector<PlanPoint>& points, double PlanPoint::*field) {
  if (points.size() < 2) {
    throw std::invalid_argument("a plan trajectory needs at least 2 points, got " +
                                std::to_string(points.size()));
  }
  std::vector<double> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PlanPoint& p = points[i];
    if (!std::isfinite(p.t) || !std::isfinite(p.x) || !std::isfinite(p.y) ||
        !std::isfinite(p.phi)) {
      throw std::invalid_argument("plan point " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(p.t > points[i - 1].t)) {
      throw std::invalid_argument("plan point " + std::to_string(i) + ": time does not increase");
    }
    out.push_back(p.*field);
  }
  return out;
}
}  // namespace

Reference::Reference(const std::vector<PlanPoint>& points)
    : x_(column(points, &PlanPoint::t), column(points, &PlanPoint::x)),
      y_(column(points, &PlanPoint::t), column(points, &PlanPoint::y)),
      phi_(column(points, &PlanPoint::t),
           unwrap_headings(column(headings_along_motion(points), &PlanPoint::phi))) {
  // The plan's own start and goal headings, unwrapped next to the spline's ends.
  start_heading_ =
      phi_.at(start_time()).value + wrap_angle(points.front().phi - phi_.at(start_time()).value);
  end_heading_ =
      phi_.at(end_time()).value + wrap_angle(points.back().phi - phi_.at(end_time()).value);
}

ReferenceSample Reference::at(double t) const {
  if (t < start_time() || t > end_time()) {
    // At rest in the plan's start or goal pose.
    ReferenceSample r;
    const bool before = t < start_time();
    const double at = before ? start_time() : end_time();
    r.q = {x_.at(at).value, y_.at(at).value, before ? start_heading_ : end_heading_};
    r.before_start = before;
    r.after_end = !before;
    return r;
  }
  const auto x = x_.at(t), y = y_.at(t), phi = phi_.at(t);
  const double s = std::sin(phi.value), c = std::cos(phi.value);
  ReferenceSample r;
  r.q = {x.value, y.value, phi.value};
  const double omega = phi.first;
  r.v = {x.first * c + y.first * s, omega};
  // d/dt (x' cos phi + y' sin phi) = x'' cos + y'' sin + phi' (-x' sin + y' cos)
  r.v_dot = {x.second * c + y.second * s + omega * (-x.first * s + y.first * c), phi.second};
  r.lateral_speed = std::abs(-x.first * s + y.first * c);
  return r;
}

}  // namespace duo::controller
