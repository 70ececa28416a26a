#include "duo/planner/trajectory_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "duo/core/feasibility.hpp"
#include "duo/planner/constraints.hpp"
#include "duo/common/log.hpp"
#include "half_step_problem.hpp"
#include "ipopt_solver.hpp"
#include "require.hpp"

namespace duo::planner {
namespace {

// Rounds of "solve, then add the object pairs and chord samples that became violated".
constexpr int kActivationRounds = 3;

}  // namespace

void OptimizerSettings::validate() const {
  internal::require_positive("optimizer", "net_length", net_length);
  if (iterations < 0) throw std::invalid_argument("optimizer: iterations must be >= 0");
  if (ipopt_max_iterations < 1) throw std::invalid_argument("optimizer: ipopt_max_iterations must be >= 1");
}

ExpansionParams expansion_params(const core::Scenario& scenario, double net_length) {
  ExpansionParams p;
  p.mode = scenario.planner.expansion;
  p.d_max = net_length;
  p.d_min = core::separation_min(net_length, scenario.robot_radius);
  p.d_rest = 2.0 * net_length / std::numbers::pi;
  p.kd1 = scenario.planner.weights.kd1;
  p.kd2 = scenario.planner.weights.kd2;
  p.K3 = scenario.planner.weights.K3;
  p.robot_radius = scenario.robot_radius;
  return p;
}

std::vector<int> assign_coverage(const RobotPath& path, const RobotPath& other,
                                 const std::vector<core::Circle>& circles, double separation_max) {
  const int n = static_cast<int>(path.size());
  std::vector<int> out(circles.size(), -1);
  for (std::size_t j = 0; j < circles.size(); ++j) {
    const core::Vec2 c = circles[j].center;
    const double r = circles[j].radius;
    double best = std::numeric_limits<double>::infinity();
    for (int q = 1; q + 1 < n; ++q) {
      // With the other robot fixed at F, chord q spans c only if this robot stands on the
      // ray from F through c, beyond the circle and within the net: the segment
      // F + u t, t in [|c - F| + r, separation_max]. Score: how far this robot must move.
      const core::Vec2 F = other[q].head<2>(), P = path[q].head<2>();
      const double dF = (c - F).norm();
      if (dF < r) continue;  // the fixed robot stands on the circle
      const core::Vec2 u = (c - F) / dF;
      const double t_lo = dF + r, t_hi = separation_max;
      if (t_lo > t_hi) continue;  // the net is too short from there
      const double t = std::clamp((P - F).dot(u), t_lo, t_hi);
      const double move = (P - (F + t * u)).norm();
      if (move < best) {
        best = move;
        out[j] = q;
      }
    }
  }
  return out;
}

TrajectoryOptimizer::TrajectoryOptimizer(const core::Scenario& scenario, const core::DistanceField& field,
                                         const OptimizerSettings& settings)
    : scenario_(scenario),
      field_(field),
      settings_(settings),
      expansion_(expansion_params(scenario, settings.net_length)) {
  settings_.validate();
}

OptimizerResult TrajectoryOptimizer::run(const DuoPath& baseline, const RunControl& control) const {
  auto log = duo::log::get("planner");
  const core::PlannerOptions& po = scenario_.planner;
  const OptimizerMargins& m = settings_.margins;
  internal::HalfStepSettings hs;
  hs.field = &field_;
  hs.circles = scenario_.circles;
  hs.objects = scenario_.objects;
  hs.weights = po.weights;
  hs.smoothness = {po.weights.b1, po.weights.b2, po.weights.b3};
  hs.distance = {po.weights.t1, po.weights.t2, 1e-3};
  hs.expansion = expansion_.params();
  hs.step_length_max = po.step_length_max * m.step_length_factor;
  hs.step_turn_max = po.step_turn_max * m.step_turn_factor;
  hs.sin_heading_tolerance = std::sin(m.heading_tolerance);
  hs.clearance_min = std::max(po.safety_margin, scenario_.robot_radius) + m.clearance_extra;
  hs.chord_clearance_min = m.chord_clearance;
  hs.chord_sample_spacing = m.chord_sample_spacing;
  hs.object_clearance = scenario_.robot_radius;
  for (const core::ObjectSpec& o : scenario_.objects) {
    const double room = field_.distance(o.position) - (hs.object_clearance + o.size / std::sqrt(2.0));
    hs.object_slack.push_back(room < hs.clearance_min + 0.005 ? m.object_slack : 0.0);
  }
  hs.separation_margin = m.separation;
  internal::IpoptSettings ipopt;
  ipopt.max_iterations = settings_.ipopt_max_iterations;

  OptimizerResult result;
  result.path = baseline;
  // The best path so far by (infeasibility, cost), when the caller can score paths.
  DuoPath best = baseline;
  double best_score = control.infeasibility ? control.infeasibility(baseline) : 0.0;
  double best_cost = std::numeric_limits<double>::infinity();
  auto consider = [&](int step, double cost) {
    if (!control.infeasibility) return;
    const double score = control.infeasibility(result.path);
    if (score < best_score || (score == best_score && cost < best_cost)) {
      best = result.path;
      best_score = score;
      best_cost = cost;
      result.best_half_step = step;
    }
  };
  for (int step = 1; step <= settings_.iterations; ++step) {
    const bool left = step % 2 == 1;
    RobotPath& mine = left ? result.path.left : result.path.right;
    const RobotPath& other = left ? result.path.right : result.path.left;
    // Each circle goes to the chord this robot can make span it with the least motion.
    const std::vector<int> assignment =
        assign_coverage(mine, other, scenario_.circles, expansion_.upper_bound() - 2 * m.separation);
    // Coverage is elastic except in the last two half-steps (one per robot).
    hs.coverage_hard = step > settings_.iterations - 2;
    internal::HalfStepProblem problem(mine, other, left, hs, assignment);
    const double violation_before = problem.max_violation();
    if (const auto [row, amount] = problem.worst_row(); row >= 0 && amount > 1e-4) {
      const auto& r = problem.rows()[static_cast<std::size_t>(row)];
      log->debug("  worst before: {} at point {} by {:.3g}", internal::to_string(r.kind), r.i, amount);
    }
    const double cost_before = problem.objective();
    internal::HalfStepOutcome outcome;
    for (int round = 0; round < kActivationRounds; ++round) {
      outcome = internal::solve_half_step(
          problem, ipopt, control.should_stop, [&](int iter, double cost) {
            if (control.on_iteration) control.on_iteration(result.ipopt_iterations + iter, cost);
          });
      result.ipopt_iterations += outcome.iterations;
      if (outcome.status == internal::HalfStepOutcome::Status::kStopped) break;
      if (problem.activate_violated() == 0) break;
    }
    ++result.half_steps;
    result.last_status = outcome.message;
    const double violation_after = problem.max_violation();
    const double cost_after = problem.objective();
    const bool converged = outcome.status == internal::HalfStepOutcome::Status::kSolved ||
                           outcome.status == internal::HalfStepOutcome::Status::kAcceptable;
    // Keep the new path when it is no less feasible and Ipopt converged or lowered the cost,
    // or when it is strictly less infeasible.
    const bool feasible_enough = violation_after <= std::max(violation_before, 1e-5);
    const bool accept = (feasible_enough && (converged || cost_after < cost_before)) ||
                        violation_after < violation_before - 1e-9;
    log->debug("half-step {} ({}): {} after {} iterations, cost {:.1f} -> {:.1f}, violation {:.2e} -> {:.2e}{}",
               step, left ? "left" : "right", outcome.message, outcome.iterations, cost_before, cost_after,
               violation_before, violation_after, accept ? "" : ", refused");
    if (const auto [row, amount] = problem.worst_row(); row >= 0 && amount > 1e-4) {
      const auto& r = problem.rows()[static_cast<std::size_t>(row)];
      log->debug("  worst: {} at point {} by {:.3g}", internal::to_string(r.kind), r.i, amount);
    }
    if (accept) {
      mine = problem.path();
      consider(step, cost_after);
    } else {
      result.notes.push_back("half-step " + std::to_string(step) + " (" + (left ? "left" : "right") +
                             "): " + outcome.message);
    }
    if (outcome.status == internal::HalfStepOutcome::Status::kStopped) {
      result.stopped = true;
      break;
    }
  }
  if (control.infeasibility) result.path = best;
  return result;
}

}  // namespace duo::planner
