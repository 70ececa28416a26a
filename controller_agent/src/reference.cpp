#include "duo/controller/reference.hpp"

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
      phi_(column(points, &PlanPoint::t), unwrap_headings(column(points, &PlanPoint::phi))) {}

ReferenceSample Reference::at(double t) const {
  const auto x = x_.at(t), y = y_.at(t), phi = phi_.at(t);
  const double s = std::sin(phi.value), c = std::cos(phi.value);
  ReferenceSample r;
  r.q = {x.value, y.value, phi.value};
  const double omega = phi.first;
  r.v = {x.first * c + y.first * s, omega};
  // d/dt (x' cos phi + y' sin phi) = x'' cos + y'' sin + phi' (-x' sin + y' cos)
  r.v_dot = {x.second * c + y.second * s + omega * (-x.first * s + y.first * c), phi.second};
  r.lateral_speed = std::abs(-x.first * s + y.first * c);
  r.before_start = t < start_time();
  r.after_end = t > end_time();
  return r;
}

}  // namespace duo::controller
