#include "duo/planner/cost_report.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "duo/planner/costs/distance.hpp"
#include "duo/planner/costs/obstacle.hpp"
#include "duo/planner/costs/smoothness.hpp"
#include "duo/planner/plan_path.hpp"
#include "duo/planner/trajectory_optimizer.hpp"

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

core::CostTerms evaluate_plan_costs(const core::Plan& plan, const core::Scenario& scenario) {
  if (plan.left.size() != plan.right.size() || plan.left.size() < 2) {
    throw std::invalid_argument(
        "costs of a plan: the trajectories have " + std::to_string(plan.left.size()) + " and " +
        std::to_string(plan.right.size()) + " points (two or more each, as many as each other)");
  }
  const DuoPath path = path_of(plan);
  const core::DistanceField field(scenario.grid);
  const ExpansionCostFunction expansion(expansion_params(scenario, plan.net_length));
  return evaluate_costs(path, scenario, field, expansion);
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
