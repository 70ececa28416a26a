#include "mission.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <tuple>
#include <utility>

#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/planner_service/remote_client.hpp"
#include "duo/services/time.hpp"

namespace duo::cli::demo {
namespace {

using namespace std::chrono_literals;

double wall_now() { return services::to_seconds(services::now_stamp()); }

using controller::AgentState;
using hardware_bridge::BridgeState;

// A state for the progress lines: as received, "?" before the first.
std::string shown(const std::string& received) { return received.empty() ? "?" : received; }

// A controller in its safe state. (A refused plan is seen on its plan id, not its reason.)
std::optional<std::string> controller_fault(const std::string& robot, const RobotView& r) {
  if (r.controller_state == AgentState::kStopped) {
    return fmt::format("controller-{} stopped: {}", robot, r.controller_reason);
  }
  return std::nullopt;
}

// What an agent last said, for a message naming it.
std::string agent_said(const RobotView& r) {
  return fmt::format("it reports plan {}, {}{}", r.plan_id, shown(r.controller_state_text),
                     r.controller_reason.empty() ? "" : ": " + r.controller_reason);
}

}  // namespace

Mission::Mission(MissionMonitor& monitor, Stack& stack, int domain, std::string scenario_name,
                 const DemoOptions& options)
    : monitor_(monitor),
      stack_(stack),
      domain_(domain),
      options_(options),
      bridges_{BridgeWatch("left", options.rules.bridge_grace),
               BridgeWatch("right", options.rules.bridge_grace)} {
  state_.scenario = std::move(scenario_name);
  state_.state = MissionPhase::kPlanning;
  heartbeat_ = std::thread([this] { heartbeat(); });
}

Mission::~Mission() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  heartbeat_.join();
}

void Mission::heartbeat() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    monitor_.publish_mission(state_);
    wake_.wait_for(lock, 500ms, [this] { return stopping_; });  // 2 Hz (topics.md)
  }
}

void Mission::set_state(MissionPhase state, const std::string& message) {
  std::lock_guard lock(mutex_);
  state_.state = state;
  state_.message = message;
}

void Mission::publish_final(MissionPhase state, const std::string& message) {
  std::lock_guard lock(mutex_);
  state_.state = state;
  state_.message = message;
  monitor_.publish_mission(state_);
}

core::Plan Mission::plan(const core::Scenario& scenario) {
  auto log = log::get("demo");
  set_state(MissionPhase::kPlanning, "planning on the service");
  core::Plan failed;
  failed.scenario = scenario.name;
  try {
    stack_.start_planner();
  } catch (const std::runtime_error& e) {
    failed.message = e.what();
    return failed;
  }
  planner_service::RemoteOptions o;
  o.domain_id = domain_;
  o.timeout = std::chrono::milliseconds(static_cast<long>(options_.planning_timeout_s * 1000));
  // The service reports up to 10 times a second; one line a second (and every new stage) is
  // enough to show it is working. Progress arrives on one DDS thread.
  auto last = std::make_shared<std::pair<std::string, std::chrono::steady_clock::time_point>>();
  o.on_progress = [log, last](const planner_service::RemoteProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.stage == last->first && now - last->second < 1s) return;
    *last = {p.stage, now};
    log->info("planning {}: iteration {}, cost {:.1f}, {:.1f} s", p.stage, p.iteration, p.cost,
              p.elapsed_s);
  };
  o.should_cancel = [] { return app::shutdown_requested(); };
  try {
    core::Plan p = planner_service::plan_remote(scenario, o);
    if (app::shutdown_requested()) {
      p.status = core::PlanStatus::kError;
      p.message = "interrupted while planning";
    }
    log->info("plan {}{}: net {:.3f} m, N = {}, {:.1f} s", core::to_string(p.status),
              p.message.empty() ? "" : " (" + p.message + ")", p.net_length, p.left.size(),
              p.timing.total);
    return p;
  } catch (const planner_service::NoService& e) {
    failed.message = e.what();
    return failed;
  }
}

std::string Mission::wait_for(const std::function<bool(const MonitorSnapshot&)>& ready,
                              double timeout_s, const std::string& what) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  for (;;) {
    const MonitorSnapshot s = monitor_.snapshot();
    if (ready(s)) return {};
    if (auto fault = first_fault(s, false)) return *fault + " while waiting for " + what;
    if (std::chrono::steady_clock::now() >= deadline) {
      return fmt::format("timed out after {:.0f} s waiting for {}", timeout_s, what);
    }
    app::wait_for_shutdown(20ms);  // returns at once on SIGINT/SIGTERM
  }
}

MissionOutcome Mission::execute(const std::filesystem::path& scenario_file,
                                const core::Plan& plan) {
  auto log = log::get("demo");
  MissionOutcome outcome;
  std::string why = start_stack(scenario_file, plan);
  if (why.empty()) why = start_plan(plan, outcome);
  if (why.empty()) why = follow(plan, outcome);
  const bool interrupted = app::shutdown_requested();
  // The wheels first (docs/demo.md, "Stop"): the bridges write zero torque and the
  // controllers go safe; then the final state, the wait for zero torque, and the processes
  // one by one (Stack::stop).
  monitor_.publish_stop(why.empty() ? "mission done" : why);
  if (why.empty()) {
    publish_final(MissionPhase::kDone, "plan complete");
    log->info("mission done after {:.1f} s", outcome.duration_s);
  } else {
    outcome.failures.push_back(why);
    publish_final(interrupted ? MissionPhase::kAborted : MissionPhase::kFailed, why);
    log->error("{}", why);
  }
  if (auto not_stopped = stop_wheels(); !not_stopped.empty()) {
    outcome.failures.push_back(not_stopped);
    log->error("{}", not_stopped);
  }
  return outcome;
}

std::string Mission::stop_wheels() {
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::milliseconds(static_cast<long>(options_.rules.stop_timeout * 1000));
  // A bridge that never reported, or whose process has ended, cannot stop anything now.
  const auto counts = [this](const char* robot, const RobotView& r) {
    return !r.bridge_state_text.empty() && stack_.running(std::string("bridge-") + robot);
  };
  const auto stopped = [&](const MonitorSnapshot& s) {
    return (!counts("left", s.left) || wheels_at_zero(s.left)) &&
           (!counts("right", s.right) || wheels_at_zero(s.right));
  };
  if (monitor_.wait_until(stopped, deadline)) {
    log::get("demo")->info("both bridges report zero torque written");
    return {};
  }
  const MonitorSnapshot s = monitor_.snapshot();
  for (const auto& [robot, r] : {std::pair{"left", s.left}, std::pair{"right", s.right}}) {
    if (counts(robot, r) && !wheels_at_zero(r)) {
      return fmt::format(
          "bridge-{} did not report zero torque written within {:.1f} s of /duo/stop ({}{})", robot,
          options_.rules.stop_timeout, shown(r.bridge_state_text),
          r.bridge_reason.empty() ? "" : ": " + r.bridge_reason);
    }
  }
  return {};
}

// 2. The simulator, then a bridge and a controller per robot on its serial lines.
std::string Mission::start_stack(const std::filesystem::path& scenario_file,
                                 const core::Plan& plan) {
  set_state(MissionPhase::kStarting, "starting the simulator, bridges and controllers");
  try {
    stack_.start_sim(scenario_file, plan.net_length);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  const auto sim_ready = [&](const MonitorSnapshot&) { return stack_.sim_output().state().ready; };
  if (auto why = wait_for(sim_ready, 30, "the simulator's ready line"); !why.empty()) return why;
  const auto sim = stack_.sim_output().state();
  for (const char* robot : {"left", "right"}) {
    if (!sim.ports.count(robot)) return std::string("the simulator gave no pty for ") + robot;
  }
  try {
    for (const char* robot : {"left", "right"}) {
      stack_.start_robot(robot, sim.ports.at(robot), options_.controller);
    }
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  const auto stack_up = [](const MonitorSnapshot& s) {
    const auto running = [](const RobotView& r) { return r.bridge_state == BridgeState::kRunning; };
    return running(s.left) && running(s.right) && s.left.controller_state &&
           s.right.controller_state;
  };
  return wait_for(stack_up, 30, "bridges running and controllers reporting");
}

// 3. The plan, a few seconds ahead, re-sent until both agents acknowledge it (a sample DDS
// lost, an agent that joined late): an agent answers a duplicate "already accepted".
std::string Mission::start_plan(const core::Plan& plan, MissionOutcome& outcome) {
  auto log = log::get("demo");
  const MissionRules& rules = options_.rules;
  outcome.timing.start_time = wall_now() + rules.start_delay;
  const double ack_by = outcome.timing.start_time - rules.ack_margin;
  outcome.timing.started = true;
  int sent = 0;
  double next_send = 0;
  for (;;) {
    const double now = wall_now();
    const MonitorSnapshot s = monitor_.snapshot();
    const bool left = has_accepted(s.left, kPlanId);
    const bool right = has_accepted(s.right, kPlanId);
    if (left && right) {
      log->info("plan {} accepted by both controllers after {} send{}; it starts in {:.1f} s",
                kPlanId, sent, sent == 1 ? "" : "s", outcome.timing.start_time - now);
      return {};
    }
    if (auto fault = first_fault(s, false)) return *fault + " before the plan's start";
    if (now >= ack_by) {
      // Nobody starts: the agents start only on a partner's same plan id, and the demo stops
      // both below.
      for (const auto& [robot, r, ok] :
           {std::tuple{"left", s.left, left}, std::tuple{"right", s.right, right}}) {
        if (!ok) {
          return fmt::format(
              "controller-{} did not accept plan {} by {:.1f} s before its start ({} sends; {})",
              robot, kPlanId, rules.ack_margin, sent, agent_said(r));
        }
      }
    }
    if (now >= next_send) {
      monitor_.publish_plan(plan, kPlanId, outcome.timing.start_time);  // same id and start
      ++sent;
      next_send = now + rules.plan_resend;
    }
    app::wait_for_shutdown(20ms);  // returns at once on SIGINT/SIGTERM
  }
}

// 4. Follow it to its end plus the settling time, or to the first fault.
std::string Mission::follow(const core::Plan& plan, MissionOutcome& outcome) {
  const double duration = plan.left.back().t;
  const double end = outcome.timing.start_time + duration + options_.settle_s;
  double next_print = 0;
  for (;;) {
    const double now = wall_now();
    const double elapsed = now - outcome.timing.start_time;
    outcome.duration_s = std::max(0.0, elapsed);
    const MonitorSnapshot s = monitor_.snapshot();
    report_progress(s, elapsed, duration);
    if (now >= next_print) {
      print_progress(s, elapsed, duration);
      next_print = now + 2.0;
    }
    if (auto fault = first_fault(s, true)) return *fault;
    const auto done = [](const RobotView& r) { return r.controller_state == AgentState::kDone; };
    if (done(s.left) && done(s.right)) return "";
    if (now >= end) {
      return fmt::format("controllers not done {:.0f} s after the plan's end (left {}, right {})",
                         options_.settle_s, shown(s.left.controller_state_text),
                         shown(s.right.controller_state_text));
    }
    app::wait_for_shutdown(100ms);
  }
}

void Mission::report_progress(const MonitorSnapshot& s, double elapsed, double duration) {
  std::lock_guard lock(mutex_);
  state_.state = elapsed < 0 ? MissionPhase::kStarting : MissionPhase::kExecuting;
  state_.message = "";
  state_.plan_id = kPlanId;
  state_.elapsed = elapsed;
  state_.progress = std::clamp(elapsed / duration, 0.0, 1.0);
  state_.objects_total = s.objects_total;
  state_.objects_in_net = s.objects_in_net;
}

void Mission::print_progress(const MonitorSnapshot& s, double elapsed, double duration) {
  std::cerr << fmt::format(
      "demo: {:5.1f}/{:.1f} s  left {} err {:.3f} m (max {:.3f})  right {} err {:.3f} m "
      "(max {:.3f})  objects in net {}/{}\n",
      elapsed, duration, shown(s.left.controller_state_text), s.left.tracking_error,
      s.left.tracking_error_max, shown(s.right.controller_state_text), s.right.tracking_error,
      s.right.tracking_error_max, s.objects_in_net, s.objects_total);
}

std::optional<std::string> Mission::first_fault(const MonitorSnapshot& s, bool plan_accepted) {
  if (auto ended = stack_.first_ended()) return *ended;
  const double now = wall_now();
  const RobotView* views[] = {&s.left, &s.right};
  for (std::size_t i = 0; i < 2; ++i) {
    if (auto fault = bridges_[i].update(*views[i], now)) return fault;
  }
  for (const auto& [robot, r] : {std::pair{"left", s.left}, std::pair{"right", s.right}}) {
    if (auto fault = controller_fault(robot, r)) return fault;
    if (plan_accepted && r.plan_id != kPlanId) {
      return fmt::format("controller-{} is no longer on plan {} ({})", robot, kPlanId,
                         agent_said(r));
    }
  }
  if (app::shutdown_requested()) return "interrupted";
  return std::nullopt;
}

}  // namespace duo::cli::demo
