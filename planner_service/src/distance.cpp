#include "duo/planner/costs/distance.hpp"

#include <cmath>

#include "duo/core/geometry.hpp"
#include "duo/planner/radial.hpp"

namespace duo::planner {
namespace {

// sqrt(s^2 + eps^2) - eps as a function of s = |v|, with its derivatives in s.
Scalar1 smoothed_norm(double s, double eps) {
  const double h = std::sqrt(s * s + eps * eps);
  return {h - eps, s / h, eps * eps / (h * h * h)};
}

}  // namespace

LocalTerm distance_term(const RobotPath& path, int i, const DistanceWeights& w) {
  LocalTerm t = LocalTerm::consecutive(i, 2);
  const Eigen::Vector2d v = path[i + 1].head<2>() - path[i].head<2>();
  const double s = v.norm();
  const double eps = w.smoothing;
  // Translation part: w.r.t. v it is radial; d v / d p_i = -I, d v / d p_{i+1} = +I.
  // Written directly in v (not through radial_derivatives) so s = 0 stays well defined.
  const double h = std::sqrt(s * s + eps * eps);
  const Eigen::Vector2d g = w.t1 * v / h;
  const Eigen::Matrix2d H =
      w.t1 * (Eigen::Matrix2d::Identity() / h - v * v.transpose() / (h * h * h));
  t.value = w.t1 * (h - eps);
  t.gradient.segment<2>(0) = -g;
  t.gradient.segment<2>(3) = g;
  t.hessian.block<2, 2>(0, 0) = H;
  t.hessian.block<2, 2>(3, 3) = H;
  t.hessian.block<2, 2>(0, 3) = -H;
  t.hessian.block<2, 2>(3, 0) = -H;
  // Heading part: a smoothed |dphi|.
  const double dphi = path[i + 1][2] - path[i][2];
  const Scalar1 a = smoothed_norm(std::abs(dphi), eps);
  const double sign = dphi >= 0 ? 1.0 : -1.0;
  t.value += w.t2 * a.value;
  t.gradient[2] += -w.t2 * a.d1 * sign;
  t.gradient[5] += w.t2 * a.d1 * sign;
  t.hessian(2, 2) += w.t2 * a.d2;
  t.hessian(5, 5) += w.t2 * a.d2;
  t.hessian(2, 5) -= w.t2 * a.d2;
  t.hessian(5, 2) -= w.t2 * a.d2;
  return t;
}

double distance_cost(const RobotPath& path, const DistanceWeights& w) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    sum += w.t1 * (path[i + 1].head<2>() - path[i].head<2>()).norm();
    sum += w.t2 * std::abs(core::wrap_angle(path[i + 1][2] - path[i][2]));
  }
  return sum;
}

}  // namespace duo::planner
