#include "duo/planner/costs/smoothness.hpp"

namespace duo::planner {

LocalTerm smoothness_term(const RobotPath& path, int i, const SmoothnessWeights& w) {
  LocalTerm t = LocalTerm::consecutive(i - 1, 3);
  const State acc = path[i - 1] - 2.0 * path[i] + path[i + 1];
  const double b[3] = {w.b1, w.b2, w.b3};
  const double stencil[3] = {1.0, -2.0, 1.0};
  for (int c = 0; c < 3; ++c) {
    t.value += b[c] * acc[c] * acc[c];
    for (int k = 0; k < 3; ++k) {
      t.gradient[3 * k + c] = 2.0 * b[c] * acc[c] * stencil[k];
      for (int m = 0; m < 3; ++m)
        t.hessian(3 * k + c, 3 * m + c) = 2.0 * b[c] * stencil[k] * stencil[m];
    }
  }
  return t;
}

double smoothness_cost(const RobotPath& path, const SmoothnessWeights& w) {
  double sum = 0.0;
  for (int i = 1; i + 1 < static_cast<int>(path.size()); ++i)
    sum += smoothness_term(path, i, w).value;
  return sum;
}

}  // namespace duo::planner
