#include "stages.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "duo/common/log.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/planner/baseline.hpp"
#include "duo/planner/cost_report.hpp"
#include "duo/planner/cover_detour.hpp"
#include "duo/planner/offset_profile.hpp"
#include "duo/planner/planner.hpp"
#include "duo/planner/sweep.hpp"
#include "retime.hpp"

namespace duo::planner::internal {
namespace {

// The centerline's normals are averaged over this much arc before the robots are placed on
// them [m] (centerline.hpp, smooth_headings).
constexpr double kNormalSmoothing = 0.3;

// Circles no offset could span: both robots detour so the chord passes over them. The
// detours drive both ways, so the headings are set again from the motion. Returns the tips.
std::vector<std::size_t> detour_unspanned(const StageInputs& in, const LengthContext& c,
                                          DuoPath& fine, const OffsetProfile& profile) {
  CoverDetourOptions co;
  co.robot_clearance = c.offsets.robot_clearance;
  co.separation_min = c.offsets.separation_min;
  co.separation_max = c.offsets.separation_max;
  const CoverDetours detours =
      insert_cover_detours(fine, profile.unspanned, in.scenario.circles, in.field, co);
  duo::log::get("planner")->debug(
      "baseline for net {:.3f} m: {} circle(s) no offset spans, {} detour(s), {} missed",
      c.net_length, profile.unspanned.size(), detours.tips.size(), detours.missed.size());
  const core::Scenario& s = in.scenario;
  set_headings_from_motion(fine.left, s.start_left.phi, s.goal_left.phi, kHeadingLookahead);
  set_headings_from_motion(fine.right, s.start_right.phi, s.goal_right.phi, kHeadingLookahead);
  return detours.tips;
}

// The offsets of the robots along each normal (Eqs. 1-3 as the preference and requirement of
// one search, offset_profile.hpp) and the robots' own headings, with detours for the circles
// no offset spans (their tips go to `keep`); where the search finds no profile at all,
// Eqs. 1-3 point by point.
DuoPath place_duo(const StageInputs& in, const LengthContext& c,
                  const std::vector<core::Pose2>& fine, std::vector<std::size_t>* keep) {
  const core::Scenario& s = in.scenario;
  const std::optional<OffsetProfile> profile = plan_offsets(fine, in.field, s.circles, c.offsets);
  if (!profile) {
    // The duo does not fit side by side somewhere: Eqs. 1-3 point by point, for the
    // optimiser to repair.
    duo::log::get("planner")->debug(
        "baseline for net {:.3f} m: no offset profile, Eqs. 1-3 point by point", c.net_length);
    return build_baseline(fine, s.circles, c.baseline);
  }
  DuoPath placed = place_robots(fine, s.circles, *profile, s.start_left.phi, s.start_right.phi,
                                s.goal_left.phi, s.goal_right.phi);
  if (profile->relaxed_spots > 0) {
    duo::log::get("planner")->debug(
        "baseline for net {:.3f} m: the duo fits side by side nowhere at {} spot(s); "
        "relaxed there for the optimiser to repair",
        c.net_length, profile->relaxed_spots);
  }
  if (!profile->unspanned.empty()) *keep = detour_unspanned(in, c, placed, *profile);
  return placed;
}

// N: the scenario's, or enough for the path's length and turning (auto_point_count); a
// path needing more than the caller's limit is refused.
int point_count(const core::Scenario& s, double centerline_length, const DuoProgress& progress,
                int max_N) {
  const int n =
      s.planner.N ? *s.planner.N
                  : auto_point_count(s, centerline_length, progress.progress.back(), progress.turn);
  if (n > max_N) {
    throw StageError(Stage::kBaseline, PlanFailure::kTooManyPoints,
                     "the path needs N = " + std::to_string(n) +
                         " points, more than the limit of " + std::to_string(max_N));
  }
  if (n < 5) {  // core refuses such a scenario and auto_point_count gives 10 or more
    throw StageError(Stage::kBaseline, PlanFailure::kInternal,
                     "N must be at least 5, got " + std::to_string(n));
  }
  return n;
}

// What plan.md's checks read of a path at this length: its trajectories, the net, the step.
core::Plan plan_of(const StageInputs& in, const LengthContext& c, const DuoPath& path) {
  core::Plan plan;
  plan.scenario = in.scenario.name;
  plan.net_length = c.net_length;
  plan.d_min = c.d_min;
  plan.d_rest = c.d_rest;
  plan.step_time = in.scenario.planner.step_time;
  plan.left = to_trajectory(path.left, plan.step_time);
  plan.right = to_trajectory(path.right, plan.step_time);
  return plan;
}

}  // namespace

Centerline centerline_stage(const StageInputs& in, const LengthContext& c) {
  return build_centerline(in.scenario, in.field, c.centerline);
}

Route place_stage(const StageInputs& in, const LengthContext& c, const Centerline& centerline,
                  int max_N) {
  const core::Scenario& s = in.scenario;
  const int fine_n = std::max(50, static_cast<int>(std::ceil(centerline.length / 0.01)) + 1);
  std::vector<core::Pose2> fine =
      resample(centerline.polyline, fine_n, s.start_left.phi, s.goal_left.phi);
  smooth_headings(fine, kNormalSmoothing);
  Route r;
  r.fine = place_duo(in, c, fine, &r.keep);
  const double turn_scale = s.planner.step_length_max / s.planner.step_turn_max;
  const DuoProgress progress = duo_progress(r.fine, turn_scale);
  const int n = point_count(s, centerline.length, progress, max_N);
  r.picks = retime(progress.progress, n, r.keep);
  duo::log::get("planner")->debug(
      "centerline for net {:.3f} m: {:.2f} m through {} circles, N = {}", c.net_length,
      centerline.length, s.circles.size(), n);
  return r;
}

DuoPath baseline_stage(const StageInputs& in, const Route& route) {
  DuoPath b;
  for (double pick : route.picks) {
    const std::size_t k = std::min(static_cast<std::size_t>(pick), route.fine.left.size() - 2);
    const double f = pick - static_cast<double>(k);
    b.left.push_back((1 - f) * route.fine.left[k] + f * route.fine.left[k + 1]);
    b.right.push_back((1 - f) * route.fine.right[k] + f * route.fine.right[k + 1]);
  }
  // The ends are the scenario's poses exactly; headings stay unwrapped along each path.
  auto pin = [](RobotPath& p, const core::Pose2& start, const core::Pose2& goal) {
    p.front() = State(start.x, start.y, start.phi);
    for (std::size_t i = 1; i < p.size(); ++i)
      p[i][2] = p[i - 1][2] + core::wrap_angle(p[i][2] - p[i - 1][2]);
    const double before = p[p.size() - 2][2];
    p.back() = State(goal.x, goal.y, before + core::wrap_angle(goal.phi - before));
  };
  pin(b.left, in.scenario.start_left, in.scenario.goal_left);
  pin(b.right, in.scenario.start_right, in.scenario.goal_right);
  return b;
}

OptimizerResult optimize_stage(const StageInputs& in, const LengthContext& c,
                               const DuoPath& baseline, const RunControl& control) {
  const TrajectoryOptimizer optimizer(in.scenario, in.field, c.optimizer);
  return optimizer.run(baseline, control);
}

core::Plan check_stage(const StageInputs& in, const LengthContext& c, const DuoPath& path,
                       const core::OptimizerSummary& optimizer, const std::string& first_note) {
  const core::Scenario& s = in.scenario;
  core::Plan plan = plan_of(in, c, path);
  const ExpansionCostFunction expansion(expansion_params(s, c.net_length));
  plan.cost = evaluate_costs(path, s, in.field, expansion);
  plan.optimizer = optimizer;
  const core::FeasibilityReport check = core::check_plan(s, plan);
  plan.feasible = check.feasible;
  plan.violations = check.violations;
  plan.status = check.feasible ? core::PlanStatus::kOk : core::PlanStatus::kInfeasible;
  if (!check.feasible) {
    std::ostringstream msg;
    msg << "optimize: the best plan for net length " << c.net_length << " m fails "
        << check.violations.size()
        << " check(s), first: " << core::to_string(check.violations.front().check) << " ("
        << check.violations.front().detail << ")";
    if (!first_note.empty()) msg << "; " << first_note;
    plan.message = msg.str();
  }
  return plan;
}

PathScore path_infeasibility(const StageInputs& in, const LengthContext& c, const DuoPath& path) {
  return {infeasibility(core::check_plan(in.scenario, plan_of(in, c, path)).violations),
          static_cast<int>(objects_not_gathered(in.scenario, path, c.net_length).size())};
}

// Ipopt repairs a step or a clearance locally but never brings back a chord it moved off an
// object, so a path that covers everything is the better one to keep (Algorithm 1) and to
// search round (the net length).
double infeasibility(const std::vector<core::Violation>& violations) {
  double score = 0.0;
  for (const core::Violation& v : violations) {
    score += v.check == core::FeasibilityCheck::kGathering ? 100.0 : 1.0;
  }
  return score;
}

core::Trajectory to_trajectory(const RobotPath& p, double step_time) {
  core::Trajectory t;
  t.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.push_back({static_cast<double>(i) * step_time, p[i][0], p[i][1], core::wrap_angle(p[i][2])});
  }
  return t;
}

}  // namespace duo::planner::internal
