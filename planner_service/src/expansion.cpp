#include "duo/planner/costs/expansion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace duo::planner {
namespace {

// How close to the poles of the two barriers the exact formula is used; beyond, a quadratic
// continuation. At the lower guard tan^2 is about 100 (k_d1 * 100 = 2000 per point by default).
constexpr double kLowerGuardAngle = 0.1;  // [rad] from -pi/2

Scalar1 taylor(const Scalar1& at, double x0, double x) {
  const double h = x - x0;
  return {at.value + at.d1 * h + 0.5 * at.d2 * h * h, at.d1 + at.d2 * h, at.d2};
}

}  // namespace

ExpansionCostFunction::ExpansionCostFunction(const ExpansionParams& p) : p_(p) {
  if (!(p.d_min > 0 && p.d_min < p.d_rest && p.d_rest < p.d_max)) {
    throw std::invalid_argument("expansion cost needs 0 < d_min < d_rest < d_max, got d_min " +
                                std::to_string(p.d_min) + ", d_rest " + std::to_string(p.d_rest) +
                                ", d_max " + std::to_string(p.d_max));
  }
  gamma1_ = std::numbers::pi / (2.0 * (p.d_rest - p.d_min));
  lo_guard_ = p.d_min + kLowerGuardAngle / gamma1_;
  hi_guard_ = p.d_max - std::min(0.02, 0.1 * (p.d_max - p.d_rest));
  at_lo_guard_ = u_shape_raw(lo_guard_);
  at_hi_guard_ = u_shape_raw(hi_guard_);
}

Scalar1 ExpansionCostFunction::u_shape_raw(double d) const {
  if (d <= p_.d_rest) {
    // k_d1 tan^2(gamma1 (d - d_rest)), since gamma2 = -gamma1 d_rest.
    const double T = std::tan(gamma1_ * (d - p_.d_rest));
    const double s = 1.0 + T * T;
    return {p_.kd1 * T * T, p_.kd1 * 2.0 * T * s * gamma1_,
            p_.kd1 * gamma1_ * gamma1_ * 2.0 * s * (1.0 + 3.0 * T * T)};
  }
  // k_d2 e^2 + e^2 / m^2 with e = d - d_rest, m = d_max - d (the sign-fixed second branch).
  const double e = d - p_.d_rest;
  const double m = p_.d_max - d;
  const double m2 = m * m;
  return {p_.kd2 * e * e + e * e / m2, 2.0 * p_.kd2 * e + 2.0 * e / m2 + 2.0 * e * e / (m2 * m),
          2.0 * p_.kd2 + 2.0 / m2 + 8.0 * e / (m2 * m) + 6.0 * e * e / (m2 * m2)};
}

Scalar1 ExpansionCostFunction::smooth(double d) const {
  switch (p_.mode) {
    case core::ExpansionCost::kNone:
      return {};
    case core::ExpansionCost::kFixed: {
      const double e = d - p_.d_rest;
      return {p_.K3 * e * e, 2.0 * p_.K3 * e, 2.0 * p_.K3};
    }
    case core::ExpansionCost::kUShape:
      break;
  }
  if (d < lo_guard_) return taylor(at_lo_guard_, lo_guard_, d);
  if (d > hi_guard_) return taylor(at_hi_guard_, hi_guard_, d);
  return u_shape_raw(d);
}

double ExpansionCostFunction::reported(double d) const {
  switch (p_.mode) {
    case core::ExpansionCost::kNone:
      return 0.0;
    case core::ExpansionCost::kFixed:
      return smooth(d).value;
    case core::ExpansionCost::kUShape:
      break;
  }
  if (d < p_.d_min || d > p_.d_max) return p_.K3;
  return smooth(d).value;
}

double ExpansionCostFunction::lower_bound() const {
  return p_.mode == core::ExpansionCost::kNone ? 2.0 * p_.robot_radius : p_.d_min;
}

double ExpansionCostFunction::upper_bound() const {
  return p_.mode == core::ExpansionCost::kNone ? std::numeric_limits<double>::infinity() : p_.d_max;
}

LocalTerm ExpansionCostFunction::term(const RobotPath& path, const RobotPath& other, int i) const {
  LocalTerm t = LocalTerm::consecutive(i, 1);
  if (p_.mode == core::ExpansionCost::kNone) return t;
  const Eigen::Vector2d v = path[i].head<2>() - other[i].head<2>();
  const double d = v.norm();
  if (d < 1e-9) return t;  // robots on top of each other: the separation constraint acts
  const Scalar1 f = smooth(d);
  t.set_radial(v, f);
  return t;
}

double expansion_cost(const ExpansionCostFunction& f, const RobotPath& a, const RobotPath& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    sum += f.reported((a[i].head<2>() - b[i].head<2>()).norm());
  }
  return sum;
}

}  // namespace duo::planner
