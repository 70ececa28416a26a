#include "demo.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

#include "duo/common/app.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/core/plot.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/cost_report.hpp"
#include "duo/planner_service/remote_client.hpp"
#include "duo/services/time.hpp"
#include "environment.hpp"
#include "mission/monitor.hpp"
#include "mission/runner.hpp"
#include "run_summary.hpp"
#include "stack.hpp"
#include "trace_analysis.hpp"

namespace duo::cli::demo {
namespace fs = std::filesystem;

void DemoOptions::validate() const {
  if (controller != "mrac" && controller != "model") {
    throw std::invalid_argument("--controller: expected mrac or model, got '" +
                                input::printable(controller, 40) + "'");
  }
  if (pose != "lidar" && pose != "truth") {
    throw std::invalid_argument("--pose: expected lidar or truth, got '" +
                                input::printable(pose, 40) + "'");
  }
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(speed, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != speed.size() || v != 1.0) {
    throw std::invalid_argument(
        "--speed: only 1 (real time) is supported, got '" + input::printable(speed, 40) +
        "': the bridges and controllers run on the wall clock (no /clock topic)");
  }
  if (out.empty()) throw std::invalid_argument("--out: must not be empty");
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    throw std::invalid_argument("--out " + input::path_message(out, "is a file, not a directory"));
  }
  if (runs < 1 || runs > kMaxRuns) {
    throw std::invalid_argument(fmt::format("--runs: expected 1 to {}, got {}", kMaxRuns, runs));
  }
  config::validate(rules, "duo demo", "mission");
}

std::vector<std::string> DemoOptions::controllers() const {
  if (compare) return {"mrac", "model"};
  return {controller};
}

namespace {

using namespace std::chrono_literals;
using mission::MissionEnd;
using mission::MissionPhase;
using mission::MissionReport;

// The executed plot draws the net as it lay this often (Figs. 4 and 7b of the paper) [s].
constexpr double kNetEvery_s = 5.0;

// What only the simulator knows, into the report: the collisions (its summary line), where the
// objects ended and where the robots really went (its trace: cli.md defines the demo's tracking
// error on the simulated positions).
// The paths the simulator saw driven: every step, and at the plan's points (both empty when
// its trace cannot be read).
struct DrivenPaths {
  core::Plan every_step;  // for the executed figure
  core::Plan at_points;   // point for point with the plan: its costs, the runs' spread
};

DrivenPaths analyse_trace(const Stack& stack, const mission::MissionMonitor& monitor,
                          const DemoOptions& options, const core::Scenario& scenario,
                          const core::Plan& plan, double start_time, const fs::path& out,
                          MissionReport& report) {
  auto log = log::get("demo");
  const auto sim = stack.sim_output().state();
  if (sim.summary) {
    report.collisions =
        duo::mission::Collisions{sim.summary->robot_robot, sim.summary->robot_obstacle};
  } else {
    report.failures.push_back("no summary line from the simulator (collisions unknown)");
  }
  Trace trace;
  try {
    trace = read_trace(stack.trace_file());
  } catch (const TraceError& e) {
    report.failures.push_back(e.what());
    return {};
  }
  // Trace time t is wall time ready_wall + t; plan time is wall time - start_time.
  const double offset = start_time - sim.ready_wall;
  const double end = report.duration_s;
  const auto l = tracking_error(trace, true, plan.left, offset, end);
  const auto r = tracking_error(trace, false, plan.right, offset, end);
  report.left = {l.rms_m, l.max_m};
  report.right = {r.rms_m, r.max_m};
  if (options.pose == "lidar") {
    const auto accuracy = [&](bool left) {
      const auto e = localisation_error(trace, left, monitor.pose_log(left), sim.ready_wall);
      return duo::mission::LocalisationAccuracy{e.rms_m, e.max_m, e.heading_rms_rad};
    };
    report.localisation = std::pair{accuracy(true), accuracy(false)};
  }
  report.objects = duo::mission::ObjectCount{
      static_cast<int>(scenario.objects.size()),
      duo::mission::delivered_objects(trace.final_objects, scenario.goal_left.position(),
                                      scenario.goal_right.position(), plan.net_length)};
  const core::Plan executed = executed_plan(trace, plan, offset, end);
  // Eq. 10 on the driven paths, point for point with the plan (Fig. 5f's executed costs).
  core::Plan driven = driven_at_plan_points(trace, plan, offset);
  if (driven.left.size() == plan.left.size() && driven.left.size() >= 2) {
    try {
      report.executed_cost = planner::evaluate_plan_costs(driven, scenario);
    } catch (const std::invalid_argument& e) {
      log->warn("executed costs: {}", e.what());
    }
  }
  try {
    core::PlotOptions po;
    po.title = fmt::format("{} - executed ({}), net {:.2f} m", scenario.name, report.controller,
                           plan.net_length);
    po.net_shapes = net_shapes(trace, offset, end, kNetEvery_s);
    po.net_shapes_label = fmt::format("net every {:g} s", kNetEvery_s);
    if (executed.left.size() >= 2) {
      for (const char* name : {"executed.png", "executed.svg"})
        core::plot_plan(scenario, &executed, out / name, po);
    }
  } catch (const core::PlotError& e) {
    log->warn("executed plot: {}", e.what());
  }
  // The controllers run with the built-in robot description, so its limit is theirs.
  const std::string title =
      fmt::format("{} - wheel torques ({})", scenario.name, report.controller);
  for (const char* name : {"wheel_torques.png", "wheel_torques.svg"}) {
    try {
      plot_wheel_torques(trace, offset, end, RobotDescription{}.torque_limit, title, out / name);
    } catch (const core::PlotError& e) {
      log->warn("wheel torque plot: {}", e.what());
    }
  }
  return {executed, std::move(driven)};
}

// cli.md's success: every object delivered, no collision, both robots within 0.10 m of their
// goals (the mission's own report has judged the goals and the faults).
void judge(MissionReport& report) {
  if (report.objects && report.objects->delivered < report.objects->total) {
    report.failures.push_back(fmt::format("{} of {} objects delivered", report.objects->delivered,
                                          report.objects->total));
  }
  if (report.collisions &&
      (report.collisions->robot_robot > 0 || report.collisions->robot_obstacle > 0)) {
    report.failures.push_back(fmt::format("collisions: {} robot-robot, {} robot-obstacle",
                                          report.collisions->robot_robot,
                                          report.collisions->robot_obstacle));
  }
  report.success = report.failures.empty();
}

// 1. Plan on the planning service, as an operator's laptop would.
core::Plan plan_on_service(Stack& stack, const core::Scenario& scenario, int domain,
                           double timeout_s) {
  auto log = log::get("demo");
  core::Plan failed;
  failed.scenario = scenario.name;
  try {
    stack.start_planner();
  } catch (const std::runtime_error& e) {
    failed.message = e.what();
    return failed;
  }
  planner_service::RemoteOptions o;
  o.domain_id = domain;
  o.timeout = std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  // The service reports up to 10 times a second; one line a second (and every new stage) is
  // enough to show it is working. Progress arrives on one DDS thread.
  auto last = std::make_shared<std::pair<std::string, std::chrono::steady_clock::time_point>>();
  o.on_progress = [log, last](const planner_service::RemoteProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.stage == last->first && now - last->second < 1s) return;
    *last = {p.stage, now};
    log->info("planning {}: iteration {}, cost {:.1f}, {:.1f} s{}", p.stage, p.iteration, p.cost,
              p.elapsed_s, p.message.empty() ? "" : ", " + input::printable(p.message, 200));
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

// Waits for `ready` with a deadline, failing early on a process that ended or an interrupt;
// returns an empty string when ready, else why not.
std::string wait_for(Stack& stack, const mission::MissionMonitor& monitor,
                     const std::function<bool(const mission::MonitorSnapshot&)>& ready,
                     double timeout_s, const std::string& what) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  for (;;) {
    if (ready(monitor.snapshot())) return {};
    if (auto ended = stack.first_ended()) return *ended + " while waiting for " + what;
    if (app::shutdown_requested()) return "interrupted while waiting for " + what;
    if (std::chrono::steady_clock::now() >= deadline) {
      return fmt::format("timed out after {:.0f} s waiting for {}", timeout_s, what);
    }
    app::wait_for_shutdown(20ms);  // returns at once on SIGINT/SIGTERM
  }
}

// 2. The simulator, then a bridge and a controller per robot on its serial lines, until every
// bridge runs and every controller and pose is heard.
std::string start_stack(Stack& stack, const mission::MissionMonitor& monitor,
                        const fs::path& scenario_file, const core::Plan& plan,
                        const DemoOptions& options, const std::string& controller) {
  try {
    stack.start_sim(scenario_file, plan.net_length, options.pose == "truth");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  const auto sim_ready = [&](const mission::MonitorSnapshot&) {
    return stack.sim_output().state().ready;
  };
  if (auto why = wait_for(stack, monitor, sim_ready, 30, "the simulator's ready line");
      !why.empty()) {
    return why;
  }
  const auto sim = stack.sim_output().state();
  for (const char* robot : {"left", "right"}) {
    if (!sim.ports.count(robot)) return std::string("the simulator gave no pty for ") + robot;
  }
  try {
    for (const char* robot : {"left", "right"}) {
      stack.start_robot(robot, sim.ports.at(robot), controller, plan.net_length);
      if (options.pose == "lidar") stack.start_localizer(robot, scenario_file);
    }
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  const auto stack_up = [](const mission::MonitorSnapshot& s) {
    const auto up = [](const mission::RobotView& r) {
      return r.bridge_state == hardware_bridge::BridgeState::kRunning && r.controller_state &&
             r.pose;
    };
    return up(s.left) && up(s.right);
  };
  return wait_for(stack, monitor, stack_up, 30, "bridges running, controllers and poses heard");
}

// What every run of one demo shares: the task, its plan, the domain.
struct DemoTask {
  const DemoOptions& options;
  core::Scenario scenario;
  fs::path scenario_file;
  int domain{0};
  core::Plan plan;
};

// The report's fields that come from the plan, before anything has moved.
MissionReport report_of_plan(const DemoTask& task, const std::string& controller) {
  MissionReport report;
  report.scenario = task.scenario.name;
  report.controller = controller;
  report.plan_status = task.plan.status;
  report.plan_N = static_cast<int>(task.plan.left.size());
  report.plan_cost_total = task.plan.cost.total;
  report.planned_cost = task.plan.cost;
  report.planning_s = task.plan.timing.total;
  report.net_length = task.plan.net_length;
  report.objects = duo::mission::ObjectCount{static_cast<int>(task.scenario.objects.size()), 0};
  return report;
}

struct RunOutcome {
  MissionReport report;  // its processes: the run's own (not the planner)
  DrivenPaths driven;    // from the simulator's trace; empty: none
};

// Steps 3 to 7 for one controller, everything in `out`: a fresh simulator (the objects back
// where the scenario puts them), bridges and controllers, the mission, the stop, the trace.
// Each run has its own monitor, so no latched plan of an earlier run reaches its agents.
RunOutcome run_once(const DemoTask& task, const std::string& controller, const fs::path& out) {
  auto log = log::get("demo");
  RunOutcome outcome{report_of_plan(task, controller), {}};
  MissionReport& report = outcome.report;
  std::error_code ec;
  fs::create_directories(out / "logs", ec);
  if (ec) {
    report.failures.push_back(
        input::path_message(out / "logs", "cannot be created: " + ec.message()));
    return outcome;
  }
  Stack stack(program_dir(), out, task.domain);
  mission::MissionMonitor monitor(task.domain, "demo");
  mission::MissionHeartbeat heartbeat(monitor);
  heartbeat.set_scenario(task.scenario.name);
  mission::MissionOptions mission_options;
  mission_options.rules = task.options.rules;
  mission_options.out = out;
  mission::MissionRunner runner(monitor, heartbeat, mission_options);

  heartbeat.announce(MissionPhase::kStarting, "starting the simulator, bridges and controllers");
  if (auto why =
          start_stack(stack, monitor, task.scenario_file, task.plan, task.options, controller);
      !why.empty()) {
    report.failures.push_back(why);
    heartbeat.finish(app::shutdown_requested() ? MissionPhase::kAborted : MissionPhase::kFailed,
                     why);
    log->error("{}", why);
    stack.stop(std::chrono::seconds(5));
    report.processes = stack.records();
    return outcome;
  }

  // The same mission `duo mission run` runs: preflight, start, follow, report.
  mission::MissionResult result = runner.run(task.plan, task.scenario);
  if (result.end == MissionEnd::kRefused) {
    heartbeat.finish(MissionPhase::kFailed, "refused by its preflight");
  }
  report.plan_id = result.report.plan_id;
  report.duration_s = result.report.duration_s;
  report.left = result.report.left;
  report.right = result.report.right;
  report.pacing = result.report.pacing;
  for (const auto& f : result.report.failures) {
    if (f.find("objects delivered") == std::string::npos) report.failures.push_back(f);
  }
  // The run ends here: the wheels first (/duo/stop, both bridges at zero torque written), then
  // the processes one by one (docs/demo.md, "Stop").
  monitor.publish_stop(result.end == MissionEnd::kSucceeded ? "demo done" : "demo ending");
  if (auto not_stopped = runner.wait_wheels_stopped(); !not_stopped.empty()) {
    report.failures.push_back(not_stopped);
  }
  stack.stop(std::chrono::seconds(5));  // each, in order

  // What really happened, from the simulator's own record.
  if (result.start_time > 0) {
    outcome.driven = analyse_trace(stack, monitor, task.options, task.scenario, result.sent,
                                   result.start_time, out, report);
  }
  judge(report);
  report.processes = stack.records();
  return outcome;
}

// report.json, the reasons it is not a success, and the one line a run ends with.
void save_and_print(const MissionReport& report, const fs::path& out, const std::string& label) {
  auto log = log::get("demo");
  save_report(report, out / "report.json");
  if (!report.failures.empty()) log->error("not a success: {}", fmt::join(report.failures, "; "));
  const auto objects = report.objects.value_or(duo::mission::ObjectCount{});
  std::cout << fmt::format("{}{}: {}, {}/{} objects delivered, tracking rms {:.3f}/{:.3f} m\n",
                           label, report.scenario, report.success ? "success" : "failed",
                           objects.delivered, objects.total, report.left.rms_m, report.right.rms_m);
  std::cout << "report: " << (out / "report.json").string() << "\n";
}

// One colour per controller on the overlay, apart from the plan's blue and red.
core::ChartColour overlay_colour(const std::string& controller) {
  return controller == "model" ? core::ChartColour{0.60, 0.30, 0.70}
                               : core::ChartColour{0.00, 0.60, 0.50};
}

// overlay.png/.svg: the plan and every run's driven paths over it (Figs. 5 and 8), one colour
// per controller.
void plot_overlay(const DemoTask& task, const std::vector<RunRecord>& runs,
                  const std::vector<DrivenPaths>& driven, const fs::path& out) {
  core::PlotOptions po;
  std::vector<std::string> controllers;  // of each overlay, in order
  for (const ControllerSummary& s : summarise(runs)) {
    po.overlays.push_back(
        {fmt::format("{}, {} run{} driven", s.controller, s.runs, s.runs == 1 ? "" : "s"),
         overlay_colour(s.controller),
         {}});
    controllers.push_back(s.controller);
  }
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto at = std::find(controllers.begin(), controllers.end(), runs[k].controller);
    auto& paths = po.overlays[static_cast<std::size_t>(at - controllers.begin())].paths;
    for (const core::Trajectory* t : {&driven[k].every_step.left, &driven[k].every_step.right}) {
      std::vector<core::Vec2> path;
      for (const auto& p : *t) path.emplace_back(p.x, p.y);
      paths.push_back(std::move(path));
    }
  }
  // Where a controller completed two runs or more: the spread of its runs about their mean
  // path, point for point, for each robot (Fig. 8's ribbon).
  for (const std::string& controller : controllers) {
    std::array<std::vector<core::Trajectory>, 2> complete;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const core::Plan& p = driven[k].at_points;
      if (runs[k].controller != controller || p.left.size() != task.plan.left.size()) continue;
      complete[0].push_back(p.left);
      complete[1].push_back(p.right);
    }
    if (complete[0].size() < 2) continue;
    for (int robot = 0; robot < 2; ++robot) {
      const RunSpread spread = run_spread(complete[robot]);
      po.bands.push_back({robot == 0
                              ? fmt::format("{}, spread of {} runs", controller, complete[0].size())
                              : std::string(),
                          overlay_colour(controller), spread.mean, spread.radius});
    }
  }
  po.title = fmt::format("{} - the plan and {} driven run{}, net {:.2f} m", task.scenario.name,
                         runs.size(), runs.size() == 1 ? "" : "s", task.plan.net_length);
  for (const char* name : {"overlay.png", "overlay.svg"}) {
    try {
      core::plot_plan(task.scenario, &task.plan, out / name, po);
    } catch (const core::PlotError& e) {
      log::get("demo")->warn("overlay plot: {}", e.what());
    }
  }
}

// --compare and --runs K: each run in <out>/<controller>-<k>/, the controllers taking turns
// (so a machine that slows down over the runs slows both alike), then summary.json, the
// table and the overlay. Exit 0 only when every run succeeded.
int run_several(const DemoTask& task, const fs::path& out) {
  std::vector<RunRecord> runs;
  std::vector<DrivenPaths> driven;
  for (int k = 1; k <= task.options.runs; ++k) {
    for (const std::string& controller : task.options.controllers()) {
      if (app::shutdown_requested()) break;
      const std::string dir = fmt::format("{}-{}", controller, k);
      log::get("demo")->info("run {} ({} of {})", dir, runs.size() + 1,
                             task.options.runs * task.options.controllers().size());
      RunOutcome outcome = run_once(task, controller, out / dir);
      save_and_print(outcome.report, out / dir, dir + " ");
      runs.push_back({controller, k, dir, std::move(outcome.report)});
      driven.push_back(std::move(outcome.driven));
    }
  }
  const auto summaries = summarise(runs);
  save_summary(runs, summaries, out / "summary.json");
  plot_overlay(task, runs, driven, out);
  std::cout << summary_table(summaries);
  std::cout << "summary: " << (out / "summary.json").string() << "\n";
  const bool all =
      !runs.empty() && !app::shutdown_requested() &&
      std::all_of(runs.begin(), runs.end(), [](const RunRecord& r) { return r.report.success; });
  return all ? app::kExitOk : app::kExitFailed;
}

}  // namespace

int run_demo(const DemoOptions& options) {
  auto log = log::get("demo");
  options.validate();  // std::invalid_argument -> exit 2 with its line
  DemoTask task{options, {}, {}, 0, {}};
  try {
    task.scenario_file = find_scenario(options.scenario);
    task.scenario = core::load_scenario(task.scenario_file);
  } catch (const core::ScenarioError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  }
  // From here every phase polls for a signal (and stops what it started); before, a signal
  // ends the program at once.
  app::install_signal_handlers();
  const fs::path out(options.out);
  std::error_code ec;
  fs::create_directories(out / "logs", ec);
  if (ec) {
    throw std::invalid_argument(
        "--out " + input::path_message(out / "logs", "cannot be created: " + ec.message()));
  }

  std::optional<DomainClaim> claim;
  if (!options.domain) claim.emplace();
  task.domain = options.domain ? app::resolve_domain(options.domain) : claim->id();
  log->info("{}: DDS domain {}, output in {}", task.scenario.name, task.domain, out.string());

  // 1. The plan, once, on the planning service; it runs until every run is done, and is
  // stopped last.
  Stack planning(program_dir(), out, task.domain);
  {
    mission::MissionMonitor monitor(task.domain, "demo");
    mission::MissionHeartbeat heartbeat(monitor);
    heartbeat.set_scenario(task.scenario.name);
    heartbeat.announce(MissionPhase::kPlanning, "planning on the service");
    task.plan = plan_on_service(planning, task.scenario, task.domain, options.planning_timeout_s);
    if (task.plan.status != core::PlanStatus::kOk) {
      heartbeat.finish(
          MissionPhase::kFailed,
          fmt::format("plan {}: {}", core::to_string(task.plan.status), task.plan.message));
    }
  }
  if (!task.plan.left.empty()) core::save_plan(task.plan, out / "plan.json");
  if (task.plan.status != core::PlanStatus::kOk) {
    MissionReport report = report_of_plan(task, options.controller);
    report.failures.push_back(
        fmt::format("plan {}{}", core::to_string(report.plan_status),
                    task.plan.message.empty() ? "" : ": " + task.plan.message));
    planning.stop(std::chrono::seconds(5));
    report.processes = planning.records();
    save_and_print(report, out, "");
    return app::kExitFailed;
  }

  if (options.several_runs()) {
    const int code = run_several(task, out);
    planning.stop(std::chrono::seconds(5));
    return code;
  }
  RunOutcome outcome = run_once(task, options.controller, out);
  planning.stop(std::chrono::seconds(5));
  auto planner = planning.records();
  outcome.report.processes.insert(outcome.report.processes.begin(), planner.begin(), planner.end());
  save_and_print(outcome.report, out, "");
  return outcome.report.success ? app::kExitOk : app::kExitFailed;
}

}  // namespace duo::cli::demo
