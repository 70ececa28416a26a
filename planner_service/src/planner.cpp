#include "duo/planner/planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/distance_field.hpp"
#include "duo/planner/net_length.hpp"
#include "duo/planner/sweep.hpp"
#include "duo/planner/trajectory_optimizer.hpp"
#include "length_context.hpp"
#include "stages.hpp"

namespace duo::planner {
namespace {

using Clock = std::chrono::steady_clock;

// Thrown inside a plan when the caller's stop request ended it; caught in plan().
struct StopRequested : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using internal::LengthContext;
using internal::StageError;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Algorithm 1's half-steps at one net length so far (Progress::half_steps, converged).
struct HalfStepCount {
  int done{0}, converged{0};
};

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

  PlanOutcome run();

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
  void report(Stage stage, int iteration, double cost, double net_length,
              HalfStepCount half_steps = HalfStepCount()) const {
    if (!options_.on_progress) return;
    std::lock_guard lock(progress_mutex_);
    options_.on_progress({stage, iteration, cost, seconds_since(started_), net_length,
                          half_steps.done, half_steps.converged});
  }

  struct StageTimes {
    double centerline{0}, baseline{0}, optimize{0};
  };
  // The plans of every net length tried by the net search, in the order tried.
  struct NetSearchLog {
    std::vector<core::Plan> plans;
    std::vector<StageTimes> times;
    std::mutex mutex;
  };
  internal::StageInputs inputs() const { return {scenario_, field_}; }
  core::Plan plan_for_length(double net_length, StageTimes* times) const;
  core::Plan search_net(StageTimes* total) const;
  void warn_of_lost_objects(const core::Plan& plan) const;
  std::vector<NetTrial> evaluate_batch(const std::vector<double>& lengths, NetSearchLog* log) const;
  double shortest_net() const;
  core::Plan error_plan(const std::string& message) const;

  const core::Scenario& scenario_;
  const PlanRequestOptions& options_;
  Clock::time_point started_, deadline_;
  mutable std::atomic<bool> cancelled_{false}, timed_out_{false};
  mutable std::mutex progress_mutex_;
  core::DistanceField field_;
};

// The stages for one net length (stages.hpp), each timed under its own name and reported
// when done; a stop request is honoured between stages and inside the optimiser.
core::Plan PlanRun::plan_for_length(double net_length, StageTimes* times) const {
  const LengthContext context =
      internal::make_length_context(scenario_, net_length, options_.linear_solver);
  const internal::StageInputs in = inputs();

  auto t = Clock::now();
  check_stop(Stage::kCenterline);
  const Centerline centerline = internal::centerline_stage(in, context);  // NoPathError
  times->centerline = seconds_since(t);
  report(Stage::kCenterline, 0, 0.0, net_length);

  t = Clock::now();
  check_stop(Stage::kBaseline);
  const internal::Route route =
      internal::place_stage(in, context, centerline, options_.limits.max_N);
  const DuoPath baseline = internal::baseline_stage(in, route);
  times->baseline = seconds_since(t);
  report(Stage::kBaseline, 0, 0.0, net_length);

  t = Clock::now();
  RunControl control;
  control.should_stop = [this] { return should_stop(); };
  HalfStepCount half_steps;
  control.on_iteration = [this, net_length, &half_steps](int iter, double cost) {
    report(Stage::kOptimize, iter, cost, net_length, half_steps);
  };
  control.on_half_step = [&half_steps](const core::HalfStepSummary& h) {
    ++half_steps.done;
    half_steps.converged += h.converged ? 1 : 0;
  };
  control.infeasibility = [&in, &context](const DuoPath& path) {
    return internal::path_infeasibility(in, context, path);
  };
  const OptimizerResult r = internal::optimize_stage(in, context, baseline, control);
  times->optimize = seconds_since(t);
  if (r.stopped) throw StopRequested(to_string(Stage::kOptimize));

  return internal::check_stage(in, context, r.path, r.summary,
                               r.notes.empty() ? std::string() : r.notes.front());
}

// Every way a plan can end in status error, typed once here (PlanFailure).
PlanOutcome PlanRun::run() {
  try {
    options_.limits.validate();
  } catch (const std::invalid_argument& e) {
    return {error_plan(e.what()), PlanFailure::kBadLimits};
  }
  try {
    field_ = core::DistanceField(scenario_.grid);
    StageTimes total;
    core::Plan best =
        scenario_.net.length ? plan_for_length(*scenario_.net.length, &total) : search_net(&total);
    best.timing.centerline = total.centerline;
    best.timing.baseline = total.baseline;
    best.timing.optimize = total.optimize;
    best.timing.total = seconds_since(started_);
    warn_of_lost_objects(best);
    report(Stage::kCheck, best.optimizer.iterations(), best.cost.total, best.net_length,
           {static_cast<int>(best.optimizer.half_steps.size()), best.optimizer.converged()});
    return {best, PlanFailure::kNone};
  } catch (const StopRequested& e) {
    if (cancelled_) return {error_plan("cancelled"), PlanFailure::kCancelled};
    return {
        error_plan("planning time limit of " + input::number(options_.limits.max_planning_time_s) +
                   " s exceeded in stage " + e.what()),
        PlanFailure::kTimeLimit};
  } catch (const NoPathError& e) {
    return {error_plan(e.what()), PlanFailure::kNoPath};
  } catch (const StageError& e) {
    return {error_plan(e.what()), e.failure()};
  } catch (const std::exception& e) {
    return {error_plan(e.what()), PlanFailure::kInternal};
  }
}

// plan.md's checks pass a plan whose robots' chord touches an object and backs off; the net,
// hanging behind the robots, would leave it there (sweep.hpp). Said once, of the plan returned.
void PlanRun::warn_of_lost_objects(const core::Plan& plan) const {
  for (const LostObject& lost : objects_not_gathered(scenario_, plan)) {
    const core::Vec2 o = scenario_.objects[lost.object].position;
    duo::log::get("planner")->warn(
        "the net would not bring objects[{}] at ({:.2f}, {:.2f}) to the goal: {}", lost.object,
        o.x(), o.y(),
        lost.caught < 0
            ? std::string("its opening never passes over it moving forwards")
            : fmt::format("caught at point {}, let out at point {}", lost.caught, lost.escape));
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
    throw StageError(Stage::kNetSearch, PlanFailure::kNoPath,
                     "no net length in the range could be planned");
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
    const int lost = planned ? static_cast<int>(objects_not_gathered(scenario_, got[k]).size()) : 0;
    trials.push_back({lengths[k],
                      planned ? got[k].cost.total : std::numeric_limits<double>::infinity(),
                      got[k].status == core::PlanStatus::kOk,
                      planned ? internal::infeasibility(got[k].violations)
                              : std::numeric_limits<double>::infinity(),
                      lost});
    report(Stage::kNetSearch, static_cast<int>(log->plans.size()), trials.back().total, lengths[k]);
    duo::log::get("planner")->info(
        "net length {:.3f} m: {} (total cost {:.1f}, objects its net would lose {})", lengths[k],
        core::to_string(got[k].status), got[k].cost.total, lost);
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

core::Plan Planner::plan(const core::Scenario& scenario) const { return run(scenario).plan; }

PlanOutcome Planner::run(const core::Scenario& scenario) const {
  PlanRun run(scenario, options_);
  return run.run();
}

core::Plan plan(const core::Scenario& scenario, const PlanRequestOptions& options) {
  return Planner(options).plan(scenario);
}

}  // namespace duo::planner
