#include "duo/planner/planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/distance_field.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/planner/baseline.hpp"
#include "duo/planner/centerline.hpp"
#include "duo/planner/cost_report.hpp"
#include "duo/planner/cover_detour.hpp"
#include "duo/planner/net_length.hpp"
#include "duo/planner/offset_profile.hpp"
#include "duo/planner/trajectory_optimizer.hpp"
#include "retime.hpp"

namespace duo::planner {
namespace {

using Clock = std::chrono::steady_clock;

// The centerline's normals are averaged over this much arc before the robots are placed on
// them [m] (centerline.hpp, smooth_headings).
constexpr double kNormalSmoothing = 0.3;

// Thrown inside a plan when the caller's stop request ended it; caught in plan().
struct StopRequested : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A stage failed in a way that leaves no plan to show: status error, message names it.
struct StageError : std::runtime_error {
  StageError(Stage s, const std::string& what)
      : std::runtime_error(std::string(to_string(s)) + ": " + what) {}
};

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One plan() call: the shared, read-only inputs plus the stop and progress plumbing.
class PlanRun {
 public:
  PlanRun(const core::Scenario& scenario, const PlanRequestOptions& options)
      : scenario_(scenario),
        options_(options),
        started_(Clock::now()),
        deadline_(started_ +
                  std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(options.limits.max_planning_time_s))) {}

  core::Plan run();

 private:
  bool should_stop() const {
    if (cancelled_.load() || timed_out_.load()) return true;
    if (options_.is_cancelled && options_.is_cancelled()) {
      cancelled_ = true;
      return true;
    }
    if (Clock::now() > deadline_) {
      timed_out_ = true;
      return true;
    }
    return false;
  }
  void check_stop(Stage stage) const {
    if (should_stop()) throw StopRequested(to_string(stage));
  }
  void report(Stage stage, int iteration, double cost, double net_length) const {
    if (!options_.on_progress) return;
    std::lock_guard lock(progress_mutex_);
    options_.on_progress({stage, iteration, cost, seconds_since(started_), net_length});
  }

  struct StageTimes {
    double centerline{0}, baseline{0}, optimize{0};
  };
  struct Route {
    Centerline centerline;
    DuoPath fine;                   // both robots on the 1 cm resampling
    std::vector<double> picks;      // the N points, as fractional indices into `fine`
    std::vector<std::size_t> keep;  // fine points that must be points of the plan (detour tips)
  };
  // The plans of every net length tried by the net search, in the order tried.
  struct NetSearchLog {
    std::vector<core::Plan> plans;
    std::vector<StageTimes> times;
    std::mutex mutex;
  };
  Route route_for(double net_length) const;
  CenterlineOptions centerline_options(double net_length) const;
  DuoPath place_duo(const std::vector<core::Pose2>& fine, double net_length,
                    std::vector<std::size_t>* keep) const;
  std::vector<std::size_t> detour_unspanned(DuoPath& fine, const OffsetProfile& profile,
                                            const OffsetProfileOptions& offsets,
                                            double net_length) const;
  int point_count(double centerline_length, const internal::DuoProgress& progress) const;
  DuoPath baseline_for(const Route& route, double net_length) const;
  core::Plan plan_for_length(double net_length, StageTimes* times) const;
  core::Plan search_net(StageTimes* total) const;
  std::vector<NetTrial> evaluate_batch(const std::vector<double>& lengths, NetSearchLog* log) const;
  double shortest_net() const;
  BaselineOptions baseline_options(double net_length) const;
  OffsetProfileOptions offset_options(double net_length) const;
  core::FeasibilityReport check_path(const DuoPath& path, double net_length) const;
  core::Plan error_plan(const std::string& message) const;

  const core::Scenario& scenario_;
  const PlanRequestOptions& options_;
  Clock::time_point started_, deadline_;
  mutable std::atomic<bool> cancelled_{false}, timed_out_{false};
  mutable std::mutex progress_mutex_;
  core::DistanceField field_;
};

// Stages 1 and 2 for one net length: the centerline, both robots placed along it on a fine
// (1 cm) resampling, and where the plan's N points sit on that.
PlanRun::Route PlanRun::route_for(double net_length) const {
  Route r;
  // NoPathError names the leg.
  r.centerline = build_centerline(scenario_, field_, centerline_options(net_length));
  const int fine_n = std::max(50, static_cast<int>(std::ceil(r.centerline.length / 0.01)) + 1);
  std::vector<core::Pose2> fine =
      resample(r.centerline.polyline, fine_n, scenario_.start_left.phi, scenario_.goal_left.phi);
  smooth_headings(fine, kNormalSmoothing);
  r.fine = place_duo(fine, net_length, &r.keep);
  const double turn_scale = scenario_.planner.step_length_max / scenario_.planner.step_turn_max;
  const internal::DuoProgress progress = internal::duo_progress(r.fine, turn_scale);
  const int n = point_count(r.centerline.length, progress);
  r.picks = internal::retime(progress.progress, n, r.keep);
  duo::log::get("planner")->debug(
      "centerline for net {:.3f} m: {:.2f} m through {} circles, N = {}", net_length,
      r.centerline.length, scenario_.circles.size(), n);
  return r;
}

CenterlineOptions PlanRun::centerline_options(double net_length) const {
  CenterlineOptions co;
  co.clearance_min = std::max(scenario_.planner.safety_margin, scenario_.robot_radius);
  co.clearance_preferred =
      co.clearance_min + core::separation_min(net_length, scenario_.robot_radius) / 2.0;
  // How far the path may pass from a circle's centre: the baseline then spans the circle
  // from that side, which needs 2 (slack + circle radius) within 90 % of the net; at most
  // 0.5 m, or a wide net's outer robot swings too far at the turns (paper-sim at 2.32 m).
  double widest = 0.0;
  for (const core::Circle& c : scenario_.circles) widest = std::max(widest, c.radius);
  co.waypoint_slack =
      std::clamp(std::min(0.3 * net_length, 0.45 * net_length - widest - 0.02), 0.0, 0.5);
  return co;
}

// Stage 2 on the fine resampling: the offsets of the robots along each normal (Eqs. 1-3 as
// the preference and requirement of one search, offset_profile.hpp) and the robots' own
// headings, with detours for the circles no offset spans (their tips go to `keep`); where
// the search finds no profile at all, Eqs. 1-3 point by point.
DuoPath PlanRun::place_duo(const std::vector<core::Pose2>& fine, double net_length,
                           std::vector<std::size_t>* keep) const {
  const OffsetProfileOptions offsets = offset_options(net_length);
  const std::optional<OffsetProfile> profile =
      plan_offsets(fine, field_, scenario_.circles, offsets);
  if (!profile) {
    // The duo does not fit side by side somewhere: Eqs. 1-3 point by point, for the
    // optimiser to repair.
    DuoPath fallback = build_baseline(fine, scenario_.circles, baseline_options(net_length));
    duo::log::get("planner")->debug(
        "baseline for net {:.3f} m: no offset profile, Eqs. 1-3 point by point", net_length);
    return fallback;
  }
  DuoPath placed =
      place_robots(fine, scenario_.circles, *profile, scenario_.start_left.phi,
                   scenario_.start_right.phi, scenario_.goal_left.phi, scenario_.goal_right.phi);
  if (profile->relaxed_spots > 0) {
    duo::log::get("planner")->debug(
        "baseline for net {:.3f} m: the duo fits side by side nowhere at {} spot(s); "
        "relaxed there for the optimiser to repair",
        net_length, profile->relaxed_spots);
  }
  if (!profile->unspanned.empty()) *keep = detour_unspanned(placed, *profile, offsets, net_length);
  return placed;
}

// Circles no offset could span: both robots detour so the chord passes over them. The
// detours drive both ways, so the headings are set again from the motion. Returns the tips.
std::vector<std::size_t> PlanRun::detour_unspanned(DuoPath& fine, const OffsetProfile& profile,
                                                   const OffsetProfileOptions& offsets,
                                                   double net_length) const {
  CoverDetourOptions co_detour;
  co_detour.robot_clearance = offsets.robot_clearance;
  co_detour.separation_min = offsets.separation_min;
  co_detour.separation_max = offsets.separation_max;
  const CoverDetours detours =
      insert_cover_detours(fine, profile.unspanned, scenario_.circles, field_, co_detour);
  duo::log::get("planner")->debug(
      "baseline for net {:.3f} m: {} circle(s) no offset spans, {} detour(s), {} missed",
      net_length, profile.unspanned.size(), detours.tips.size(), detours.missed.size());
  set_headings_from_motion(fine.left, scenario_.start_left.phi, scenario_.goal_left.phi,
                           kHeadingLookahead);
  set_headings_from_motion(fine.right, scenario_.start_right.phi, scenario_.goal_right.phi,
                           kHeadingLookahead);
  return detours.tips;
}

// N: the scenario's, or enough for the path's length and turning (auto_point_count); a
// path needing more than the caller's limit is refused.
int PlanRun::point_count(double centerline_length, const internal::DuoProgress& progress) const {
  const int n = scenario_.planner.N ? *scenario_.planner.N
                                    : auto_point_count(scenario_, centerline_length,
                                                       progress.progress.back(), progress.turn);
  if (n > options_.limits.max_N) {
    throw StageError(Stage::kCenterline, "the path needs N = " + std::to_string(n) +
                                             " points, more than the limit of " +
                                             std::to_string(options_.limits.max_N));
  }
  if (n < 5) throw StageError(Stage::kCenterline, "N must be at least 5, got " + std::to_string(n));
  return n;
}

BaselineOptions PlanRun::baseline_options(double net_length) const {
  BaselineOptions bo;
  bo.half_separation_start =
      0.5 * (scenario_.start_left.position() - scenario_.start_right.position()).norm();
  bo.half_separation_goal =
      0.5 * (scenario_.goal_left.position() - scenario_.goal_right.position()).norm();
  // Start well inside the net's band so Algorithm 1 begins near feasibility.
  bo.separation_max =
      std::max(0.9 * net_length, core::separation_min(net_length, scenario_.robot_radius) + 0.05);
  return bo;
}

OffsetProfileOptions PlanRun::offset_options(double net_length) const {
  const BaselineOptions bo = baseline_options(net_length);
  OffsetProfileOptions o;
  o.half_separation_start = bo.half_separation_start;
  o.half_separation_goal = bo.half_separation_goal;
  // A little inside the optimiser's own rows (trajectory_optimizer.hpp), so the baseline
  // starts feasible for them after smoothing and retiming.
  o.separation_min = core::separation_min(net_length, scenario_.robot_radius) + 0.03;
  // Up to nearly the whole net: spanning two circles the centerline passes between can
  // take all of it (lab-8's objects 1 and 2 need 1.31 m of a 1.45 m net).
  o.separation_max = std::max(net_length - 0.03, o.separation_min);
  o.robot_clearance = std::max(scenario_.planner.safety_margin, scenario_.robot_radius) + 0.005;
  o.circle_pad = 0.0;  // the circle already holds the safety margin
  o.chord_clearance = 0.06;
  o.reach = std::min(o.separation_max, 1.6);
  return o;
}

DuoPath PlanRun::baseline_for(const Route& route, double /*net_length*/) const {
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
  pin(b.left, scenario_.start_left, scenario_.goal_left);
  pin(b.right, scenario_.start_right, scenario_.goal_right);
  return b;
}

// How far a plan is from feasible: its failed checks, an object left behind (check 6)
// weighing as much as a hundred others. Ipopt repairs a step or a clearance locally but
// never brings back a chord it moved off an object, so a path that covers everything is the
// better one to keep (Algorithm 1) and to search round (the net length).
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

core::FeasibilityReport PlanRun::check_path(const DuoPath& path, double net_length) const {
  core::Plan plan;
  plan.net_length = net_length;
  plan.step_time = scenario_.planner.step_time;
  plan.left = to_trajectory(path.left, plan.step_time);
  plan.right = to_trajectory(path.right, plan.step_time);
  return core::check_plan(scenario_, plan);
}

core::Plan PlanRun::plan_for_length(double net_length, StageTimes* times) const {
  const auto tc = Clock::now();
  check_stop(Stage::kCenterline);
  const Route route = route_for(net_length);
  times->centerline = seconds_since(tc);
  report(Stage::kCenterline, 0, 0.0, net_length);
  const auto t0 = Clock::now();
  check_stop(Stage::kBaseline);
  const DuoPath baseline = baseline_for(route, net_length);
  times->baseline = seconds_since(t0);
  report(Stage::kBaseline, 0, 0.0, net_length);

  const auto t1 = Clock::now();
  OptimizerSettings os;
  os.net_length = net_length;
  os.iterations = scenario_.planner.iterations;
  const TrajectoryOptimizer optimizer(scenario_, field_, os);
  RunControl control;
  control.should_stop = [this] { return should_stop(); };
  control.on_iteration = [this, net_length](int iter, double cost) {
    report(Stage::kOptimize, iter, cost, net_length);
  };
  control.infeasibility = [this, net_length](const DuoPath& path) {
    return infeasibility(check_path(path, net_length).violations);
  };
  const OptimizerResult r = optimizer.run(baseline, control);
  times->optimize = seconds_since(t1);
  if (r.stopped) throw StopRequested(to_string(Stage::kOptimize));

  core::Plan plan;
  plan.scenario = scenario_.name;
  plan.net_length = net_length;
  plan.d_min = core::separation_min(net_length, scenario_.robot_radius);
  plan.d_rest = 2.0 * net_length / std::numbers::pi;
  plan.step_time = scenario_.planner.step_time;
  plan.left = to_trajectory(r.path.left, plan.step_time);
  plan.right = to_trajectory(r.path.right, plan.step_time);
  plan.cost = evaluate_costs(r.path, scenario_, field_, optimizer.expansion());
  const core::FeasibilityReport check = core::check_plan(scenario_, plan);
  plan.feasible = check.feasible;
  plan.violations = check.violations;
  plan.status = check.feasible ? core::PlanStatus::kOk : core::PlanStatus::kInfeasible;
  if (!check.feasible) {
    std::ostringstream msg;
    msg << "optimize: the best plan for net length " << net_length << " m fails "
        << check.violations.size()
        << " check(s), first: " << core::to_string(check.violations.front().check) << " ("
        << check.violations.front().detail << ")";
    if (!r.notes.empty()) msg << "; " << r.notes.front();
    plan.message = msg.str();
  }
  return plan;
}

core::Plan PlanRun::run() {
  try {
    options_.limits.validate();
    field_ = core::DistanceField(scenario_.grid);
    StageTimes total;
    core::Plan best =
        scenario_.net.length ? plan_for_length(*scenario_.net.length, &total) : search_net(&total);
    best.timing.centerline = total.centerline;
    best.timing.baseline = total.baseline;
    best.timing.optimize = total.optimize;
    best.timing.total = seconds_since(started_);
    report(Stage::kCheck, 0, best.cost.total, best.net_length);
    return best;
  } catch (const StopRequested& e) {
    return error_plan(cancelled_ ? std::string("cancelled")
                                 : "planning time limit of " +
                                       input::number(options_.limits.max_planning_time_s) +
                                       " s exceeded in stage " + e.what());
  } catch (const std::exception& e) {
    return error_plan(e.what());
  }
}

// Status error: no trajectories, the message says why.
core::Plan PlanRun::error_plan(const std::string& message) const {
  core::Plan plan;
  plan.scenario = scenario_.name;
  plan.status = core::PlanStatus::kError;
  plan.message = message;
  plan.step_time = scenario_.planner.step_time;
  plan.timing.total = seconds_since(started_);
  duo::log::get("planner")->debug("plan failed: {}", plan.message);
  return plan;
}

// Stage 4, `net.length: auto`: the net-length search, each batch of lengths planned in
// parallel. Returns the chosen length's plan with every tried length in its net_search.
core::Plan PlanRun::search_net(StageTimes* total) const {
  NetSearchLog log;
  // Search from the shortest plannable length (no sweep point is wasted below it).
  const double shortest = shortest_net();
  const double lo = std::max(scenario_.net.search_min,
                             std::min(1.01 * shortest, scenario_.net.search_max - 0.05));
  const std::vector<NetTrial> trials = search_net_length(
      lo, scenario_.net.search_max, NetSearchOptions{},
      [&](const std::vector<double>& lengths) { return evaluate_batch(lengths, &log); });
  const int b = best_trial(trials);
  core::Plan best = log.plans[static_cast<std::size_t>(b)];
  // Stage times are summed over every length tried (CPU-side work, not wall time).
  for (const StageTimes& t : log.times) {
    total->centerline += t.centerline;
    total->baseline += t.baseline;
    total->optimize += t.optimize;
  }
  for (std::size_t k = 0; k < trials.size(); ++k) {
    best.net_search.push_back({trials[k].net_length, log.plans[k].cost.total,
                               log.plans[k].cost.dist, trials[k].feasible});
  }
  std::sort(best.net_search.begin(), best.net_search.end(),
            [](const core::NetSearchEntry& a, const core::NetSearchEntry& c) {
              return a.net_length < c.net_length;
            });
  if (best.left.empty()) {
    throw StageError(Stage::kNetSearch, "no net length in the range could be planned");
  }
  return best;
}

// Too short to plan at all: narrower than the widest circle, or so short that
// d_rest = 2 d_max / pi falls below d_min = 2 r (no U-shape band left).
double PlanRun::shortest_net() const {
  double widest = 0.0;
  for (const core::Circle& c : scenario_.circles) widest = std::max(widest, 2.0 * c.radius);
  return std::max(
      {widest, 1.02 * std::numbers::pi * scenario_.robot_radius, 2.0 * scenario_.robot_radius});
}

// Plans a batch of lengths on a pool of threads (the first error is rethrown once all are
// done) and records them in `log` in the batch's order, so the plans stay deterministic.
std::vector<NetTrial> PlanRun::evaluate_batch(const std::vector<double>& lengths,
                                              NetSearchLog* log) const {
  const unsigned cores = options_.limits.max_threads > 0
                             ? static_cast<unsigned>(options_.limits.max_threads)
                             : std::max(1u, std::thread::hardware_concurrency());
  const double shortest = shortest_net();
  std::vector<core::Plan> got(lengths.size());
  std::vector<StageTimes> ts(lengths.size());
  std::vector<std::exception_ptr> errors(lengths.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < lengths.size(); k = next++) {
      try {
        if (lengths[k] <= shortest) {
          got[k].net_length = lengths[k];
          got[k].status = core::PlanStatus::kInfeasible;
          got[k].message = "net too short for this task";
          continue;
        }
        got[k] = plan_for_length(lengths[k], &ts[k]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<unsigned>(cores, static_cast<unsigned>(lengths.size())); ++t) {
    pool.emplace_back(worker);
  }
  worker();
  for (std::thread& t : pool) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  std::vector<NetTrial> trials;
  std::lock_guard lock(log->mutex);
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    const bool planned = got[k].status == core::PlanStatus::kOk || !got[k].left.empty();
    trials.push_back(
        {lengths[k], planned ? got[k].cost.total : std::numeric_limits<double>::infinity(),
         got[k].status == core::PlanStatus::kOk,
         planned ? infeasibility(got[k].violations) : std::numeric_limits<double>::infinity()});
    report(Stage::kNetSearch, static_cast<int>(log->plans.size()), trials.back().total, lengths[k]);
    duo::log::get("planner")->info("net length {:.3f} m: {} (total cost {:.1f})", lengths[k],
                                   core::to_string(got[k].status), got[k].cost.total);
    log->plans.push_back(std::move(got[k]));
    log->times.push_back(ts[k]);
  }
  return trials;
}

}  // namespace

int auto_point_count(const core::Scenario& scenario, double centerline_length_m,
                     double robot_path_length_m, double total_turn_rad) {
  const double spare = 0.85;  // use at most 85 % of each step limit
  const double by_length = std::max(centerline_length_m, robot_path_length_m) /
                           (spare * scenario.planner.step_length_max);
  const double by_turn = total_turn_rad / (spare * scenario.planner.step_turn_max);
  return std::max(10, static_cast<int>(std::ceil(std::max(by_length, by_turn))) + 1);
}

Planner::Planner(PlanRequestOptions options) : options_(std::move(options)) {}

core::Plan Planner::plan(const core::Scenario& scenario) const {
  PlanRun run(scenario, options_);
  return run.run();
}

core::Plan plan(const core::Scenario& scenario, const PlanRequestOptions& options) {
  return Planner(options).plan(scenario);
}

}  // namespace duo::planner
