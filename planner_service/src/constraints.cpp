#include "duo/planner/constraints.hpp"

#include <cmath>

#include "duo/planner/radial.hpp"

namespace duo::planner {
namespace {

// 1/2000 of a 5 cm cell: well inside one bicubic patch for almost every point, where the
// central difference of the exact gradient is exact to O(h^2).
constexpr double kHessianStep = 2.5e-5;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d xy(const State& s) { return s.head<2>(); }

}  // namespace

LocalTerm step_length_sq_term(const RobotPath& path, int i) {
  LocalTerm t = LocalTerm::consecutive(i, 2);
  const Eigen::Vector2d v = xy(path[i + 1]) - xy(path[i]);
  t.value = v.squaredNorm();
  t.gradient.segment<2>(0) = -2.0 * v;
  t.gradient.segment<2>(3) = 2.0 * v;
  const Eigen::Matrix2d I2 = 2.0 * Eigen::Matrix2d::Identity();
  t.hessian.block<2, 2>(0, 0) = I2;
  t.hessian.block<2, 2>(3, 3) = I2;
  t.hessian.block<2, 2>(0, 3) = -I2;
  t.hessian.block<2, 2>(3, 0) = -I2;
  return t;
}

LocalTerm turn_term(const RobotPath& path, int i) {
  LocalTerm t = LocalTerm::consecutive(i, 2);
  t.value = path[i + 1][2] - path[i][2];
  t.gradient[2] = -1.0;
  t.gradient[5] = 1.0;
  return t;
}

LocalTerm heading_term(const RobotPath& path, int i, double sin_theta) {
  LocalTerm t = LocalTerm::consecutive(i, 2);
  const double phi = path[i][2];
  const double c = std::cos(phi), s = std::sin(phi);
  const double dx = path[i + 1][0] - path[i][0];
  const double dy = path[i + 1][1] - path[i][1];
  const double w = -s * dx + c * dy;  // sideways
  const double u = c * dx + s * dy;   // forward
  const double k = sin_theta * sin_theta;
  t.value = w * w - k * (dx * dx + dy * dy);
  // Derivatives in (phi, dx, dy); d(dx)/d(x_i) = -1, d(dx)/d(x_{i+1}) = +1.
  const double h_phi = -2.0 * w * u;
  const double h_dx = -2.0 * w * s - 2.0 * k * dx;
  const double h_dy = 2.0 * w * c - 2.0 * k * dy;
  const double h_phiphi = 2.0 * (u * u - w * w);
  const double h_phidx = -2.0 * (-s * u + w * c);
  const double h_phidy = -2.0 * (c * u + w * s);
  const double h_dxdx = 2.0 * s * s - 2.0 * k;
  const double h_dxdy = -2.0 * s * c;
  const double h_dydy = 2.0 * c * c - 2.0 * k;
  // Local variables: 0 x_i, 1 y_i, 2 phi_i, 3 x_{i+1}, 4 y_{i+1}.
  t.gradient[0] = -h_dx;
  t.gradient[1] = -h_dy;
  t.gradient[2] = h_phi;
  t.gradient[3] = h_dx;
  t.gradient[4] = h_dy;
  Eigen::Matrix2d D;  // second derivatives in (dx, dy)
  D << h_dxdx, h_dxdy, h_dxdy, h_dydy;
  t.hessian.block<2, 2>(0, 0) = D;
  t.hessian.block<2, 2>(3, 3) = D;
  t.hessian.block<2, 2>(0, 3) = -D;
  t.hessian.block<2, 2>(3, 0) = -D;
  const Eigen::Vector2d P(h_phidx, h_phidy);  // d2h / dphi d(dx, dy)
  t.hessian(2, 2) = h_phiphi;
  t.hessian.block<1, 2>(2, 0) = -P.transpose();
  t.hessian.block<2, 1>(0, 2) = -P;
  t.hessian.block<1, 2>(2, 3) = P.transpose();
  t.hessian.block<2, 1>(3, 2) = P;
  return t;
}

Eigen::Matrix2d distance_hessian(const core::DistanceField& field, const core::Vec2& p) {
  Eigen::Matrix2d H;
  for (int c = 0; c < 2; ++c) {
    core::Vec2 e = core::Vec2::Zero();
    e[c] = kHessianStep;
    core::Vec2 gp, gm;
    field.distance(p + e, &gp);
    field.distance(p - e, &gm);
    H.col(c) = (gp - gm) / (2.0 * kHessianStep);
  }
  return 0.5 * (H + H.transpose());
}

LocalTerm clearance_term(const RobotPath& path, int i, const core::DistanceField& field) {
  LocalTerm t = LocalTerm::consecutive(i, 1);
  core::Vec2 g;
  t.value = field.distance(xy(path[i]), &g);
  t.gradient.head<2>() = g;
  t.hessian.block<2, 2>(0, 0) = distance_hessian(field, xy(path[i]));
  return t;
}

LocalTerm separation_term(const RobotPath& path, const RobotPath& other, int i) {
  LocalTerm t = LocalTerm::consecutive(i, 1);
  const Eigen::Vector2d v = xy(path[i]) - xy(other[i]);
  const double d = v.norm();
  t.value = d;
  if (d < 1e-12) return t;  // coincident: no direction; Ipopt moves off it via other rows
  Eigen::Vector2d g;
  Eigen::Matrix2d H;
  radial_derivatives(v, Scalar1{d, 1.0, 0.0}, &g, &H);
  t.gradient.head<2>() = g;
  t.hessian.block<2, 2>(0, 0) = H;
  return t;
}

LocalTerm object_clearance_sq_term(const RobotPath& path, int i, const core::Vec2& center) {
  LocalTerm t = LocalTerm::consecutive(i, 1);
  const Eigen::Vector2d v = xy(path[i]) - center;
  t.value = v.squaredNorm();
  t.gradient.head<2>() = 2.0 * v;
  t.hessian.block<2, 2>(0, 0) = 2.0 * Eigen::Matrix2d::Identity();
  return t;
}

double coverage_value(const RobotPath& left, const RobotPath& right, int i, int part,
                      const core::Vec2& center) {
  const Eigen::Vector2d L = xy(left[i]), R = xy(right[i]);
  switch (part) {
    case 0:
      return cross(R - L, center - L);
    case 1:
      return (center - L).dot(R - L);
    default:
      return (center - R).dot(L - R);
  }
}

LocalTerm coverage_term(const RobotPath& path, const RobotPath& other, bool path_is_left, int i,
                        int part, const core::Vec2& center) {
  LocalTerm t = LocalTerm::consecutive(i, 1);
  const RobotPath& left = path_is_left ? path : other;
  const RobotPath& right = path_is_left ? other : path;
  const Eigen::Vector2d L = xy(left[i]), R = xy(right[i]);
  const Eigen::Vector2d& c = center;
  t.value = coverage_value(left, right, i, part, center);
  Eigen::Vector2d g;
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  switch (part) {
    case 0:  // cross(R - L, c - L): bilinear in (L, R), so each alone has zero curvature
      g = path_is_left ? Eigen::Vector2d(R.y() - c.y(), c.x() - R.x())
                       : Eigen::Vector2d(c.y() - L.y(), L.x() - c.x());
      break;
    case 1:  // (c - L).(R - L)
      if (path_is_left) {
        g = 2.0 * L - R - c;
        H = 2.0 * Eigen::Matrix2d::Identity();
      } else {
        g = c - L;
      }
      break;
    default:  // (c - R).(L - R)
      if (path_is_left) {
        g = c - R;
      } else {
        g = 2.0 * R - L - c;
        H = 2.0 * Eigen::Matrix2d::Identity();
      }
      break;
  }
  t.gradient.head<2>() = g;
  t.hessian.block<2, 2>(0, 0) = H;
  return t;
}

LocalTerm chord_clearance_term(const RobotPath& path, const RobotPath& other, int i, double tau,
                               const core::DistanceField& field) {
  LocalTerm t = LocalTerm::consecutive(i, 1);
  const double w = 1.0 - tau;  // weight of the optimised end
  const core::Vec2 s = w * xy(path[i]) + tau * xy(other[i]);
  core::Vec2 g;
  t.value = field.distance(s, &g);
  t.gradient.head<2>() = w * g;
  t.hessian.block<2, 2>(0, 0) = w * w * distance_hessian(field, s);
  return t;
}

}  // namespace duo::planner
