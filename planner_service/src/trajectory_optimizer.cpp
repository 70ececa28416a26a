#include "duo/planner/trajectory_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "duo/common/log.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/planner/constraints.hpp"
#include "half_step_problem.hpp"
#include "ipopt_solver.hpp"
#include "require.hpp"

namespace duo::planner {
namespace {

// Rounds of "solve, then add the object pairs and chord samples that became violated".
constexpr int kActivationRounds = 3;

// What every half-step of a run shares: the scenario's costs and limits, with the margins
// that keep the optimiser's hard rows inside plan.md's checks.
internal::HalfStepSettings half_step_settings(const core::Scenario& scenario,
                                              const core::DistanceField& field,
                                              const ExpansionParams& expansion,
                                              const OptimizerMargins& m) {
  const core::PlannerOptions& po = scenario.planner;
  internal::HalfStepSettings hs;
  hs.field = &field;
  hs.circles = scenario.circles;
  hs.objects = scenario.objects;
  hs.weights = po.weights;
  hs.smoothness = {po.weights.b1, po.weights.b2, po.weights.b3};
  hs.distance = {po.weights.t1, po.weights.t2, 1e-3};
  hs.expansion = expansion;
  hs.step_length_max = po.step_length_max * m.step_length_factor;
  hs.step_turn_max = po.step_turn_max * m.step_turn_factor;
  hs.sin_heading_tolerance = std::sin(m.heading_tolerance);
  hs.clearance_min = std::max(po.safety_margin, scenario.robot_radius) + m.clearance_extra;
  hs.chord_clearance_min = m.chord_clearance;
  hs.chord_sample_spacing = m.chord_sample_spacing;
  hs.object_clearance = scenario.robot_radius;
  // An object with too little room between it and an obstacle gets its row moved in.
  for (const core::ObjectSpec& o : scenario.objects) {
    const double room =
        field.distance(o.position) - (hs.object_clearance + o.size / std::sqrt(2.0));
    hs.object_slack.push_back(room < hs.clearance_min + 0.005 ? m.object_slack : 0.0);
  }
  hs.separation_margin = m.separation;
  return hs;
}

// The best path so far by (infeasibility, cost), when the caller can score paths; the
// baseline is the first candidate.
class BestPath {
 public:
  BestPath(const DuoPath& baseline, const RunControl& control)
      : control_(control),
        best_(baseline),
        score_(control.infeasibility ? control.infeasibility(baseline) : PathScore{}) {}

  // Offers the run's current path, the result of half-step `step` at `cost`.
  void consider(OptimizerResult& result, int step, double cost) {
    if (!control_.infeasibility) return;
    const PathScore score = control_.infeasibility(result.path);
    if (score < score_ || (score == score_ && cost < cost_)) {
      best_ = result.path;
      score_ = score;
      cost_ = cost;
      result.best_half_step = step;
    }
  }
  const DuoPath& path() const { return best_; }

 private:
  const RunControl& control_;
  DuoPath best_;
  PathScore score_;
  double cost_{std::numeric_limits<double>::infinity()};
};

void log_worst_row(const internal::HalfStepProblem& problem, const char* label) {
  if (const auto [row, amount] = problem.worst_row(); row >= 0 && amount > 1e-4) {
    const auto& r = problem.rows()[static_cast<std::size_t>(row)];
    duo::log::get("planner")->debug("  {}: {} at point {} by {:.3g}", label,
                                    internal::to_string(r.kind), r.i, amount);
  }
}

// Solves the half-step, then adds the rows that became violated and solves again, at most
// kActivationRounds times: rows start active only near their bounds (a small KKT system),
// and a solve may cross a bound it did not see. Counts the Ipopt iterations into `result`.
internal::HalfStepOutcome solve_with_activation(internal::HalfStepProblem& problem,
                                                const internal::IpoptSettings& ipopt,
                                                const RunControl& control,
                                                OptimizerResult* result) {
  internal::HalfStepOutcome outcome;
  for (int round = 0; round < kActivationRounds; ++round) {
    outcome =
        internal::solve_half_step(problem, ipopt, control.should_stop, [&](int iter, double cost) {
          if (control.on_iteration) control.on_iteration(result->ipopt_iterations + iter, cost);
        });
    result->ipopt_iterations += outcome.iterations;
    if (outcome.status == internal::HalfStepOutcome::Status::kStopped) break;
    if (problem.activate_violated() == 0) break;
  }
  return outcome;
}

// A solved half-step, judged.
struct HalfStepVerdict {
  internal::HalfStepOutcome outcome;  // of the last activation round
  int iterations{0};                  // of every round
  double cost_after{0.0};
  double violation_after{0.0};  // the largest row violation at the end [row units]
  bool converged{false};
  bool accept{false};
};

// A plan file holds finite numbers only; Ipopt's dual infeasibility overflows on a failed solve.
double finite_or_max(double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::max(); }

// Solves one half-step from the problem's start and judges it: keep the new path when it is
// no less feasible and Ipopt converged or lowered the cost, or when it is strictly less
// infeasible.
HalfStepVerdict solve_and_judge(int step, bool left, internal::HalfStepProblem& problem,
                                const internal::IpoptSettings& ipopt, const RunControl& control,
                                OptimizerResult* result) {
  const double violation_before = problem.max_violation();
  log_worst_row(problem, "worst before");
  const double cost_before = problem.objective();
  HalfStepVerdict v;
  const int iterations_before = result->ipopt_iterations;
  v.outcome = solve_with_activation(problem, ipopt, control, result);
  v.iterations = result->ipopt_iterations - iterations_before;
  const double violation_after = problem.max_violation();
  v.violation_after = violation_after;
  v.cost_after = problem.objective();
  v.converged = v.outcome.status == internal::HalfStepOutcome::Status::kSolved ||
                v.outcome.status == internal::HalfStepOutcome::Status::kAcceptable;
  const bool feasible_enough = violation_after <= std::max(violation_before, 1e-5);
  v.accept = (feasible_enough && (v.converged || v.cost_after < cost_before)) ||
             violation_after < violation_before - 1e-9;
  duo::log::get("planner")->debug(
      "half-step {} ({}): {} after {} iterations, cost {:.1f} -> {:.1f}, violation {:.2e} -> "
      "{:.2e}{}",
      step, left ? "left" : "right", v.outcome.message, v.outcome.iterations, cost_before,
      v.cost_after, violation_before, violation_after, v.accept ? "" : ", refused");
  log_worst_row(problem, "worst");
  return v;
}

}  // namespace

void OptimizerSettings::validate() const {
  internal::require_positive("optimizer", "net_length", net_length);
  if (iterations < 0) throw std::invalid_argument("optimizer: iterations must be >= 0");
  if (ipopt_max_iterations < 1)
    throw std::invalid_argument("optimizer: ipopt_max_iterations must be >= 1");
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

TrajectoryOptimizer::TrajectoryOptimizer(const core::Scenario& scenario,
                                         const core::DistanceField& field,
                                         const OptimizerSettings& settings)
    : scenario_(scenario),
      field_(field),
      settings_(settings),
      expansion_(expansion_params(scenario, settings.net_length)) {
  settings_.validate();
}

// Algorithm 1: alternate half-steps, left robot first, each warm-started from the path the
// previous one left.
OptimizerResult TrajectoryOptimizer::run(const DuoPath& baseline, const RunControl& control) const {
  const OptimizerMargins& m = settings_.margins;
  internal::HalfStepSettings hs = half_step_settings(scenario_, field_, expansion_.params(), m);
  internal::IpoptSettings ipopt;
  ipopt.max_iterations = settings_.ipopt_max_iterations;
  ipopt.linear_solver = settings_.linear_solver;

  OptimizerResult result;
  result.path = baseline;
  BestPath best(baseline, control);
  for (int step = 1; step <= settings_.iterations; ++step) {
    const bool left = step % 2 == 1;
    RobotPath& mine = left ? result.path.left : result.path.right;
    const RobotPath& other = left ? result.path.right : result.path.left;
    // Each circle goes to the chord this robot can make span it with the least motion.
    const std::vector<int> assignment = assign_coverage(
        mine, other, scenario_.circles, expansion_.upper_bound() - 2 * m.separation);
    // Coverage is elastic except in the last two half-steps (one per robot).
    hs.coverage_hard = step > settings_.iterations - 2;
    internal::HalfStepProblem problem(mine, other, left, hs, assignment);
    const HalfStepVerdict v = solve_and_judge(step, left, problem, ipopt, control, &result);
    core::HalfStepSummary report;
    report.robot = left ? "left" : "right";
    report.status = v.outcome.message;
    report.converged = v.converged;
    report.iterations = v.iterations;
    report.primal_infeasibility = v.violation_after;
    report.dual_infeasibility = finite_or_max(v.outcome.dual_infeasibility);
    report.accepted = v.accept;
    result.summary.half_steps.push_back(report);
    if (control.on_half_step) control.on_half_step(report);
    if (v.accept) {
      mine = problem.path();
      best.consider(result, step, v.cost_after);
    } else {
      result.notes.push_back("half-step " + std::to_string(step) + " (" +
                             (left ? "left" : "right") + "): " + v.outcome.message);
    }
    if (v.outcome.status == internal::HalfStepOutcome::Status::kStopped) {
      result.stopped = true;
      break;
    }
  }
  if (control.infeasibility) result.path = best.path();
  return result;
}

}  // namespace duo::planner
