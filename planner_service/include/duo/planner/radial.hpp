#pragma once
// Chain rule for terms that depend on a point only through its distance to something:
// f(|v|) with v = p - c. Shared by the object potential (Eq. 6), the expansion cost (Eq. 8),
// the separation constraint and the step-length term of Eq. 4.

#include <Eigen/Core>

namespace duo::planner {

//! A scalar function of one variable at one point: value and first two derivatives.
struct Scalar1 {
  double value{0.0};
  double d1{0.0};
  double d2{0.0};
};

//! Gradient and Hessian with respect to v of f(|v|), given f, f' and f'' at r = |v| > 0:
//! grad = f' u,  Hess = f'' u u^T + (f' / r) (I - u u^T),  u = v / r.
inline void radial_derivatives(const Eigen::Vector2d& v, const Scalar1& f, Eigen::Vector2d* grad,
                               Eigen::Matrix2d* hess) {
  const double r = v.norm();
  const Eigen::Vector2d u = v / r;
  const Eigen::Matrix2d uut = u * u.transpose();
  *grad = f.d1 * u;
  *hess = f.d2 * uut + (f.d1 / r) * (Eigen::Matrix2d::Identity() - uut);
}

}  // namespace duo::planner
