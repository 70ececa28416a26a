#pragma once
// Smoothness cost, the paper's Eq. 9: J_s = sum_j b_j P(:, j)^T Q P(:, j) with Q = A^T A and
// A the second-difference matrix, i.e. the sum of squared accelerations of x, y and phi.

#include "duo/planner/local_term.hpp"

namespace duo::planner {

struct SmoothnessWeights {
  double b1{110}, b2{110}, b3{1};  // x, y, phi
};

//! The acceleration term at interior point i (1 <= i <= N-2): points i-1, i, i+1.
//! sum_j b_j (p[i-1]_j - 2 p[i]_j + p[i+1]_j)^2. Quadratic, so the Hessian is constant.
LocalTerm smoothness_term(const RobotPath& path, int i, const SmoothnessWeights& w);

//! J_s of one path (phi taken as stored, i.e. unwrapped).
double smoothness_cost(const RobotPath& path, const SmoothnessWeights& w);

}  // namespace duo::planner
