#include "duo/planner/costs/obstacle.hpp"

namespace duo::planner {

Scalar1 object_potential(double distance, double radius, double K2) {
  if (distance >= radius) return {};
  // (K2/2)(1/D - 1/r)^2; d/dD = -K2 (1/D - 1/r) / D^2; d2/dD2 = K2 (1/D^4 + 2 (1/D - 1/r) / D^3).
  const double D = distance;
  const double a = 1.0 / D - 1.0 / radius;
  return {0.5 * K2 * a * a, -K2 * a / (D * D),
          K2 * (1.0 / (D * D * D * D) + 2.0 * a / (D * D * D))};
}

LocalTerm object_term(const RobotPath& path, int i, const core::Circle& circle, double K2) {
  LocalTerm t = LocalTerm::consecutive(i, 1);
  const Eigen::Vector2d v = path[i].head<2>() - circle.center;
  const double D = v.norm();
  // At the centre itself the potential is unbounded; the optimiser never starts there
  // (baseline points sit on or outside the circles), so a zero term is a safe guard.
  if (D >= circle.radius || D < 1e-9) return t;
  const Scalar1 f = object_potential(D, circle.radius, K2);
  t.set_radial(v, f);
  return t;
}

double object_cost(const RobotPath& path, const std::vector<core::Circle>& circles, double K2) {
  double sum = 0.0;
  for (const State& s : path) {
    for (const core::Circle& c : circles) {
      sum += object_potential((s.head<2>() - c.center).norm(), c.radius, K2).value;
    }
  }
  return sum;
}

double obstacle_step_cost(const RobotPath& path, const core::DistanceField& field, double margin,
                          double K1) {
  double sum = 0.0;
  for (const State& s : path) {
    if (field.distance(s.head<2>()) < margin) sum += K1;
  }
  return sum;
}

}  // namespace duo::planner
