#include "length_context.hpp"

#include <algorithm>
#include <numbers>

#include "duo/core/feasibility.hpp"

namespace duo::planner::internal {
namespace {

CenterlineOptions centerline_options(const core::Scenario& s, double net_length) {
  CenterlineOptions co;
  co.clearance_min = std::max(s.planner.safety_margin, s.robot_radius);
  co.clearance_preferred = co.clearance_min + core::separation_min(net_length, s.robot_radius) / 2;
  // How far the path may pass from a circle's centre: the baseline then spans the circle
  // from that side, which needs 2 (slack + circle radius) within 90 % of the net; at most
  // 0.5 m, or a wide net's outer robot swings too far at the turns (paper-sim at 2.32 m).
  double widest = 0.0;
  for (const core::Circle& c : s.circles) widest = std::max(widest, c.radius);
  co.waypoint_slack =
      std::clamp(std::min(0.3 * net_length, 0.45 * net_length - widest - 0.02), 0.0, 0.5);
  return co;
}

BaselineOptions baseline_options(const core::Scenario& s, double net_length) {
  BaselineOptions bo;
  bo.half_separation_start = 0.5 * (s.start_left.position() - s.start_right.position()).norm();
  bo.half_separation_goal = 0.5 * (s.goal_left.position() - s.goal_right.position()).norm();
  // Start well inside the net's band so Algorithm 1 begins near feasibility.
  bo.separation_max =
      std::max(0.9 * net_length, core::separation_min(net_length, s.robot_radius) + 0.05);
  return bo;
}

OffsetProfileOptions offset_options(const core::Scenario& s, const BaselineOptions& bo,
                                    double net_length) {
  OffsetProfileOptions o;
  o.half_separation_start = bo.half_separation_start;
  o.half_separation_goal = bo.half_separation_goal;
  // A little inside the optimiser's own rows (trajectory_optimizer.hpp), so the baseline
  // starts feasible for them after smoothing and retiming.
  o.separation_min = core::separation_min(net_length, s.robot_radius) + 0.03;
  // Up to nearly the whole net: spanning two circles the centerline passes between can
  // take all of it (lab-8's objects 1 and 2 need 1.31 m of a 1.45 m net).
  o.separation_max = std::max(net_length - 0.03, o.separation_min);
  o.robot_clearance = std::max(s.planner.safety_margin, s.robot_radius) + 0.005;
  o.circle_pad = 0.0;  // the circle already holds the safety margin
  o.chord_clearance = 0.06;
  o.reach = std::min(o.separation_max, 1.6);
  return o;
}

}  // namespace

LengthContext make_length_context(const core::Scenario& scenario, double net_length,
                                  LinearSolver linear_solver) {
  LengthContext c;
  c.net_length = net_length;
  c.d_min = core::separation_min(net_length, scenario.robot_radius);
  c.d_rest = 2.0 * net_length / std::numbers::pi;
  c.centerline = centerline_options(scenario, net_length);
  c.baseline = baseline_options(scenario, net_length);
  c.offsets = offset_options(scenario, c.baseline, net_length);
  c.optimizer.net_length = net_length;
  c.optimizer.iterations = scenario.planner.iterations;
  c.optimizer.linear_solver = linear_solver;
  return c;
}

}  // namespace duo::planner::internal
