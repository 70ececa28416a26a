#include "runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <tuple>

#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/core/plot.hpp"
#include "duo/mission/error_plot.hpp"
#include "duo/mission/estimate_plot.hpp"
#include "duo/mission/fault_watch.hpp"
#include "duo/mission/pacing.hpp"
#include "duo/mission/tracking.hpp"
#include "duo/services/time.hpp"
#include "record/topic_recorder.hpp"

namespace duo::cli::mission {
namespace {

using namespace std::chrono_literals;
using controller::AgentState;
using duo::mission::agent_said;
using duo::mission::CheckLine;
using duo::mission::has_accepted;
using duo::mission::robot_name;
using duo::mission::wheels_at_zero;

std::string shown(const std::string& received) { return received.empty() ? "?" : received; }

}  // namespace

// ---- the heartbeat -----------------------------------------------------------------------

MissionHeartbeat::~MissionHeartbeat() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void MissionHeartbeat::announce(MissionPhase state, const std::string& message) {
  std::lock_guard lock(mutex_);
  state_.state = state;
  state_.message = message;
  if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
}

void MissionHeartbeat::progress(const duo::mission::MissionProgress& p) {
  std::lock_guard lock(mutex_);
  const std::string scenario = state_.scenario;
  state_ = p;
  state_.scenario = scenario;
}

void MissionHeartbeat::set_scenario(const std::string& name) {
  std::lock_guard lock(mutex_);
  state_.scenario = name;
}

void MissionHeartbeat::finish(MissionPhase state, const std::string& message) {
  std::lock_guard lock(mutex_);
  state_.state = state;
  state_.message = message;
  monitor_.publish_mission(state_);
}

void MissionHeartbeat::loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    monitor_.publish_mission(state_);
    wake_.wait_for(lock, 500ms, [this] { return stopping_; });  // 2 Hz (topics.md)
  }
}

// ---- the mission -------------------------------------------------------------------------

MissionRunner::MissionRunner(MissionMonitor& monitor, MissionHeartbeat& heartbeat,
                             MissionOptions options)
    : monitor_(monitor), heartbeat_(heartbeat), options_(std::move(options)) {}

std::vector<CheckLine> MissionRunner::preflight(const core::Plan& plan,
                                                const std::optional<core::Scenario>& scenario,
                                                const std::string& scenario_problem) {
  duo::mission::PreflightInput in;
  in.plan = plan;
  if (scenario) {
    in.scenario_name = scenario->name;
    if (plan.left.size() >= 2 && plan.left.size() == plan.right.size()) {
      in.feasibility = core::check_plan(*scenario, plan);
    }
  } else {
    in.scenario_problem = scenario_problem;
  }
  in.clocks = monitor_.read_clocks(options_.clock_timeout);
  // Statuses come at 10 Hz and poses at 30 Hz or more; the pose rate is counted over the last
  // second, so it means something once poses have come for a second. Wait (at most 3 s, then
  // judge what there is: the checks name what is missing) for every status and a second of
  // each robot's poses.
  const auto heard_all = [](const MonitorSnapshot& s) {
    for (const bool left : {true, false}) {
      const RobotView& r = s.robot(left);
      if (r.bridge_heard == 0 || r.controller_heard == 0 || !r.pose) return false;
      if (s.taken - r.pose_since < 1.0) return false;
    }
    return true;
  };
  monitor_.wait_until(heard_all, std::chrono::steady_clock::now() + 3s);
  in.snapshot = monitor_.snapshot();
  return duo::mission::run_preflight(in, options_.rules);
}

MissionResult MissionRunner::run(const core::Plan& plan,
                                 const std::optional<core::Scenario>& scenario,
                                 const std::string& scenario_problem) {
  auto log = log::get("mission");
  MissionResult result;
  result.report.scenario = plan.scenario;
  result.report.net_length = plan.net_length;
  result.report.plan_status = plan.status;
  result.report.plan_N = static_cast<int>(plan.left.size());
  result.report.plan_cost_total = plan.cost.total;
  result.report.planning_s = plan.timing.total;

  // 1. Preflight: nothing is published unless every check passes.
  result.preflight = preflight(plan, scenario, scenario_problem);
  for (const auto& line : result.preflight) std::cerr << "preflight " << format_check(line) << "\n";
  if (!duo::mission::preflight_passed(result.preflight)) {
    result.end = MissionEnd::kRefused;
    for (const auto& l : result.preflight) {
      if (l.level == duo::mission::CheckLevel::kFailed) {
        result.report.failures.push_back(l.name + ": " + l.detail);
      }
    }
    log->error("preflight failed: nothing was published");
    return result;
  }
  // The plan's points at the times the wheels can drive them (mission/pacing.hpp): what the
  // agents get, what the progress counts and what the tracking error is measured against.
  const duo::mission::PacedPlan paced = duo::mission::pace(plan, options_.rules.pacing);
  result.sent = paced.plan;
  result.report.pacing = MissionReport::Pacing{paced.planned_s, paced.paced_s, paced.slowed_steps};
  log->info("the plan's {:.1f} s driven in {:.1f} s: {} of {} steps slowed to the wheels",
            paced.planned_s, paced.paced_s, paced.slowed_steps,
            plan.left.empty() ? 0 : plan.left.size() - 1);
  const MonitorSnapshot before = monitor_.snapshot();
  result.report.controller = before.left.controller_law;
  // A recording of every topic heard, from here to the report.
  std::optional<TopicRecorder> recording;
  if (options_.record && !options_.out.empty()) {
    try {
      recording.emplace(monitor_.node(), options_.out / "mission.mcap");
    } catch (const std::exception& e) {
      result.report.failures.push_back(e.what());
      log->error("no recording: {}", e.what());
    }
  }

  // 2. Start: a new plan id, a common start time, both agents' acknowledgement.
  const unsigned plan_id =
      duo::mission::next_plan_id(services::wall_seconds(), before.highest_plan_id);
  result.report.plan_id = plan_id;
  const double start_time = services::wall_seconds() + options_.rules.start_delay;
  result.start_time = start_time;
  follow_since_ = steady_now();
  monitor_.start_pose_log();
  heartbeat_.announce(MissionPhase::kStarting, fmt::format("plan {} starting", plan_id));
  // One watch from the first publication to the end: a bridge's dropout keeps its grace across
  // the plan's start.
  duo::mission::FaultWatch faults(options_.rules);
  std::string why = start(paced.plan, plan_id, start_time, faults);
  // 3. Follow it to its end, or the first fault.
  if (why.empty()) why = follow(paced.plan, plan_id, start_time, faults, result);
  const double end_time = services::wall_seconds();
  result.interrupted = app::shutdown_requested();
  const auto stop = monitor_.stop_heard_since(follow_since_);
  if (!why.empty()) {
    // The wheels first: the bridges write zero torque and the controllers go safe, latched
    // until `duo stop --release`; then the report.
    monitor_.publish_stop(why);
    const bool aborted = result.interrupted || stop.has_value();
    if (stop && !result.interrupted) {
      why = fmt::format("stopped by {}: {} ({})", stop->who, stop->why, why);
    }
    heartbeat_.finish(aborted ? MissionPhase::kAborted : MissionPhase::kFailed, why);
    result.report.failures.push_back(why);
    log->error("{}", why);
    if (auto not_stopped = wait_wheels_stopped(); !not_stopped.empty()) {
      result.report.failures.push_back(not_stopped);
      log->error("{}", not_stopped);
    }
    log->warn("the stop stays engaged: `duo stop --release` once the robots are safe");
  }
  // 4. Report, from what the robots published.
  if (recording) {
    try {
      recording->close();
      log->info("recorded {} messages on {} topics in {}", recording->messages(),
                recording->recorded().size(), recording->file().string());
    } catch (const std::exception& e) {
      result.report.failures.push_back(e.what());
      log->error("{}", e.what());
    }
  }
  report(paced.plan, scenario, result, end_time, why.empty());
  result.end = result.report.success ? MissionEnd::kSucceeded : MissionEnd::kFailed;
  if (why.empty()) {
    heartbeat_.finish(result.report.success ? MissionPhase::kDone : MissionPhase::kFailed,
                      result.report.success
                          ? "plan complete"
                          : "plan complete, but " + result.report.failures.front());
  }
  return result;
}

// The plan, a few seconds ahead, re-sent until both agents acknowledge it (a sample DDS
// lost, an agent that joined late): an agent answers a duplicate "already accepted".
std::string MissionRunner::start(const core::Plan& plan, unsigned plan_id, double start_time,
                                 duo::mission::FaultWatch& faults) {
  auto log = log::get("mission");
  const MissionRules& rules = options_.rules;
  const double ack_by = start_time - rules.ack_margin;
  int sent = 0;
  double next_send = 0;
  for (;;) {
    const double now = services::wall_seconds();
    const MonitorSnapshot s = monitor_.snapshot();
    const bool left = has_accepted(s.left, plan_id);
    const bool right = has_accepted(s.right, plan_id);
    if (left && right) {
      log->info("plan {} accepted by both controllers after {} send{}; it starts in {:.1f} s",
                plan_id, sent, sent == 1 ? "" : "s", start_time - now);
      return {};
    }
    if (auto fault = faults.check(s, plan_id, false)) return *fault + " before the plan's start";
    if (app::shutdown_requested()) return "interrupted before the plan's start";
    if (now >= ack_by) {
      // Neither starts: an agent starts only on its partner's same plan id.
      for (const auto& [robot, r, ok] :
           {std::tuple{"left", s.left, left}, std::tuple{"right", s.right, right}}) {
        if (!ok) {
          return fmt::format(
              "controller-{} did not accept plan {} by {:.1f} s before its start ({} sends; {})",
              robot, plan_id, rules.ack_margin, sent, agent_said(r));
        }
      }
    }
    if (now >= next_send) {
      monitor_.publish_plan(plan, plan_id, start_time);  // the same id and start each time
      ++sent;
      next_send = now + rules.plan_resend;
    }
    app::wait_for_shutdown(20ms);  // returns at once on SIGINT/SIGTERM
  }
}

std::string MissionRunner::follow(const core::Plan& plan, unsigned plan_id, double start_time,
                                  duo::mission::FaultWatch& faults, MissionResult& result) {
  const double duration = plan.left.back().t;
  const double end = start_time + duration + options_.rules.settle;
  double next_print = 0;
  for (;;) {
    const double now = services::wall_seconds();
    const double elapsed = now - start_time;
    result.report.duration_s = std::max(0.0, elapsed);
    const MonitorSnapshot s = monitor_.snapshot();
    duo::mission::MissionProgress p;
    p.state = elapsed < 0 ? MissionPhase::kStarting : MissionPhase::kExecuting;
    p.plan_id = plan_id;
    p.elapsed = elapsed;
    p.progress = std::clamp(elapsed / duration, 0.0, 1.0);
    p.objects_total = s.objects_total;
    p.objects_in_net = s.objects_in_net;
    heartbeat_.progress(p);
    if (now >= next_print) {
      print_progress(s, elapsed, duration);
      next_print = now + 1.0;  // one line a second at most
    }
    if (auto fault = faults.check(s, plan_id, true)) return *fault;
    if (app::shutdown_requested()) return "interrupted";
    const auto done = [](const RobotView& r) { return r.controller_state == AgentState::kDone; };
    if (done(s.left) && done(s.right)) return "";
    if (now >= end) {
      return fmt::format("controllers not done {:.0f} s after the plan's end (left {}, right {})",
                         options_.rules.settle, shown(s.left.controller_state_text),
                         shown(s.right.controller_state_text));
    }
    app::wait_for_shutdown(50ms);
  }
}

std::string MissionRunner::wait_wheels_stopped() {
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::milliseconds(static_cast<long>(options_.rules.stop_timeout * 1000));
  // A bridge that has gone silent cannot stop anything now; it is named by the fault.
  const auto counts = [&](const RobotView& r, double now) {
    return duo::mission::age(r.bridge_heard, now) <= options_.rules.stale_after;
  };
  const auto stopped = [&](const MonitorSnapshot& s) {
    return (!counts(s.left, s.taken) || wheels_at_zero(s.left)) &&
           (!counts(s.right, s.taken) || wheels_at_zero(s.right));
  };
  if (monitor_.wait_until(stopped, deadline)) {
    log::get("mission")->info("both bridges report zero torque written");
    return {};
  }
  const MonitorSnapshot s = monitor_.snapshot();
  for (const bool left : {true, false}) {
    const RobotView& r = s.robot(left);
    if (counts(r, s.taken) && !wheels_at_zero(r)) {
      return fmt::format(
          "bridge-{} did not report zero torque written within {:.1f} s of /duo/stop ({}{})",
          robot_name(left), options_.rules.stop_timeout, shown(r.bridge_state_text),
          r.bridge_reason.empty() ? "" : ": " + r.bridge_reason);
    }
  }
  return {};
}

void MissionRunner::report(const core::Plan& plan, const std::optional<core::Scenario>& scenario,
                           MissionResult& result, double end_time, bool completed) {
  auto log = log::get("mission");
  MissionReport& r = result.report;
  const double until = end_time - result.start_time;
  const auto left =
      duo::mission::track(monitor_.pose_log(true), plan.left, result.start_time, until);
  const auto right =
      duo::mission::track(monitor_.pose_log(false), plan.right, result.start_time, until);
  r.left = left.summary;
  r.right = right.summary;
  const MonitorSnapshot s = monitor_.snapshot();
  if (s.objects_seen) {
    const core::Vec2 goal_left(plan.left.back().x, plan.left.back().y);
    const core::Vec2 goal_right(plan.right.back().x, plan.right.back().y);
    r.objects = duo::mission::ObjectCount{
        s.objects_total, duo::mission::delivered_objects(monitor_.objects(), goal_left, goal_right,
                                                         plan.net_length)};
    if (completed && r.objects->delivered < r.objects->total) {
      r.failures.push_back(
          fmt::format("{} of {} objects delivered", r.objects->delivered, r.objects->total));
    }
  }
  for (const bool is_left : {true, false}) {
    const auto& track = is_left ? left : right;
    const auto& goal = is_left ? plan.left.back() : plan.right.back();
    if (track.driven.empty()) {
      r.failures.push_back(fmt::format("no pose of {} during the mission", robot_name(is_left)));
      continue;
    }
    const auto& last = track.driven.back();
    const double off = std::hypot(last.x - goal.x, last.y - goal.y);
    if (completed && off > 0.10) {
      r.failures.push_back(
          fmt::format("{} ended {:.3f} m from its goal", robot_name(is_left), off));
    }
  }
  r.success = r.failures.empty();
  if (options_.out.empty()) return;
  try {
    const std::string tracking_title = fmt::format(
        "{} plan {}: tracking error (from the published poses)", plan.scenario, r.plan_id);
    const bool mrac = r.controller == "mrac";  // the model-based law estimates nothing
    const auto left_estimates = monitor_.estimate_log(true);
    const auto right_estimates = monitor_.estimate_log(false);
    const core::Plan driven = duo::mission::driven_plan(plan, left, right, plan.step_time);
    core::PlotOptions po;
    po.title =
        fmt::format("{} plan {} - driven, net {:.2f} m", plan.scenario, r.plan_id, plan.net_length);
    for (const char* ext : {".png", ".svg"}) {  // PNG to look at, SVG to print
      duo::mission::plot_tracking_error(
          left, right, options_.out / fmt::format("tracking_error{}", ext), tracking_title);
      if (mrac) {
        duo::mission::plot_estimates(left_estimates, right_estimates, r.plan_id,
                                     fmt::format("{} plan {}", plan.scenario, r.plan_id),
                                     options_.out / fmt::format("mrac_payload{}", ext),
                                     options_.out / fmt::format("mrac_drag{}", ext));
      }
      if (!scenario) continue;
      if (driven.left.size() >= 2)
        core::plot_plan(*scenario, &driven, options_.out / fmt::format("driven{}", ext), po);
      core::plot_plan(*scenario, &plan, options_.out / fmt::format("plan{}", ext));
    }
  } catch (const std::exception& e) {
    log->warn("plots: {}", e.what());
  }
}

void MissionRunner::print_progress(const MonitorSnapshot& s, double elapsed, double duration) {
  std::string objects;
  if (s.objects_seen)
    objects = fmt::format("  objects in net {}/{}", s.objects_in_net, s.objects_total);
  std::cerr << fmt::format(
      "mission: {:5.1f}/{:.1f} s  left {} err {:.3f} m (max {:.3f})  right {} err {:.3f} m "
      "(max {:.3f}){}\n",
      elapsed, duration, shown(s.left.controller_state_text), s.left.tracking_error,
      s.left.tracking_error_max, shown(s.right.controller_state_text), s.right.tracking_error,
      s.right.tracking_error_max, objects);
}

}  // namespace duo::cli::mission
