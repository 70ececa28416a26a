#pragma once
// Finite-difference checks of LocalTerm derivatives: central differences of the value give
// the gradient, central differences of the gradient give the Hessian.

#include <gtest/gtest.h>

#include <functional>

#include "duo/planner/local_term.hpp"

namespace duo::planner::test {

//! Compares t's gradient and Hessian with central differences of `eval` around `path`,
//! perturbing (x, y, phi) of each point the term lists.
inline void expect_derivatives_match(const std::function<LocalTerm(const RobotPath&)>& eval,
                                     const RobotPath& path, double tol = 1e-5, double h = 1e-6) {
  const LocalTerm t = eval(path);
  for (int a = 0; a < 3 * t.points; ++a) {
    RobotPath plus = path, minus = path;
    plus[t.index[a / 3]][a % 3] += h;
    minus[t.index[a / 3]][a % 3] -= h;
    const LocalTerm tp = eval(plus), tm = eval(minus);
    const double fd = (tp.value - tm.value) / (2 * h);
    EXPECT_NEAR(t.gradient[a], fd, tol * std::max(1.0, std::abs(fd))) << "gradient entry " << a;
    for (int b = 0; b < 3 * t.points; ++b) {
      const double fdh = (tp.gradient[b] - tm.gradient[b]) / (2 * h);
      EXPECT_NEAR(t.hessian(b, a), fdh, 1e2 * tol * std::max(1.0, std::abs(fdh)))
          << "hessian entry " << b << "," << a;
    }
  }
}

}  // namespace duo::planner::test
