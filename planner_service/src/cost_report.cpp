#include "duo/planner/cost_report.hpp"

#include <algorithm>
#include <limits>

#include "duo/planner/costs/distance.hpp"
#include "duo/planner/costs/obstacle.hpp"
#include "duo/planner/costs/smoothness.hpp"

namespace duo::planner {

core::CostTerms evaluate_costs(const DuoPath& path, const core::Scenario& scenario,
                               const core::DistanceField& field,
                               const ExpansionCostFunction& expansion) {
  const core::Weights& w = scenario.planner.weights;
  const SmoothnessWeights sw{w.b1, w.b2, w.b3};
  const DistanceWeights dw{w.t1, w.t2, 0.0};
  core::CostTerms c;
  for (const RobotPath* p : {&path.left, &path.right}) {
    c.smooth += w.a1 * smoothness_cost(*p, sw);
    c.dist += w.a2 * distance_cost(*p, dw);
    c.obs += w.a3 * (obstacle_step_cost(*p, field, scenario.planner.safety_margin, w.K1) +
                     object_cost(*p, scenario.circles, w.K2));
    c.expansion += w.a4 * expansion_cost(expansion, path.left, path.right);
  }
  c.total = c.smooth + c.dist + c.obs + c.expansion;
  return c;
}

SeparationRange separation_range(const DuoPath& path) {
  SeparationRange r{std::numeric_limits<double>::infinity(), 0.0};
  for (std::size_t i = 0; i < path.left.size(); ++i) {
    const double d = (path.left[i].head<2>() - path.right[i].head<2>()).norm();
    r.min = std::min(r.min, d);
    r.max = std::max(r.max, d);
  }
  if (path.left.empty()) r.min = 0.0;
  return r;
}

}  // namespace duo::planner
