#include "demo.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "duo/common/app.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/plot.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner_service/remote_client.hpp"
#include "duo/services/time.hpp"
#include "environment.hpp"
#include "mission.hpp"
#include "report.hpp"
#include "stack.hpp"
#include "trace_analysis.hpp"

namespace duo::cli::demo {
namespace fs = std::filesystem;

void DemoOptions::validate() const {
  if (controller != "mrac" && controller != "model") {
    throw std::invalid_argument("--controller: expected mrac or model, got '" +
                                input::printable(controller, 40) + "'");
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
  config::validate(rules, "duo demo", "mission");
}

namespace {

// What the trace says about the mission, into the report; adds why it is not a success.
void analyse_trace(const Stack& stack, const core::Scenario& scenario, const core::Plan& plan,
                   const MissionTiming& timing, const fs::path& out, DemoReport& report) {
  auto log = log::get("demo");
  const auto sim = stack.sim_output().state();
  if (sim.summary) {
    report.robot_robot = sim.summary->robot_robot;
    report.robot_obstacle = sim.summary->robot_obstacle;
  } else {
    report.failures.push_back("no summary line from the simulator (collisions unknown)");
  }
  Trace trace;
  try {
    trace = read_trace(stack.trace_file());
  } catch (const TraceError& e) {
    report.failures.push_back(e.what());
    return;
  }
  // Trace time t is wall time ready_wall + t; plan time is wall time - start_time.
  const double offset = timing.start_time - sim.ready_wall;
  const double end = report.duration_s;
  const auto l = tracking_error(trace, true, plan.left, offset, end);
  const auto r = tracking_error(trace, false, plan.right, offset, end);
  report.left = {l.rms_m, l.max_m};
  report.right = {r.rms_m, r.max_m};
  report.objects_delivered = delivered_objects(trace.final_objects, scenario.goal_left,
                                               scenario.goal_right, plan.net_length);
  const auto& last = trace.samples.back();
  const double left_off = (last.left.position() - scenario.goal_left.position()).norm();
  const double right_off = (last.right.position() - scenario.goal_right.position()).norm();
  if (left_off > 0.10)
    report.failures.push_back(fmt::format("left ended {:.3f} m from its goal", left_off));
  if (right_off > 0.10)
    report.failures.push_back(fmt::format("right ended {:.3f} m from its goal", right_off));
  try {
    core::PlotOptions po;
    po.title = fmt::format("{} - executed ({}), net {:.2f} m", scenario.name, report.controller,
                           plan.net_length);
    const core::Plan executed = executed_plan(trace, plan, offset, end);
    if (executed.left.size() >= 2) core::plot_plan(scenario, &executed, out / "executed.png", po);
  } catch (const core::PlotError& e) {
    log->warn("executed plot: {}", e.what());
  }
}

void judge(DemoReport& report) {
  if (report.objects_delivered < report.objects_total) {
    report.failures.push_back(
        fmt::format("{} of {} objects delivered", report.objects_delivered, report.objects_total));
  }
  if (report.robot_robot > 0 || report.robot_obstacle > 0) {
    report.failures.push_back(fmt::format("collisions: {} robot-robot, {} robot-obstacle",
                                          report.robot_robot, report.robot_obstacle));
  }
  report.success = report.failures.empty();
}

int finish(Stack& stack, DemoReport& report, const fs::path& out) {
  report.processes = stack.records();
  save_report(report, out / "report.json");
  auto log = log::get("demo");
  if (!report.failures.empty()) log->error("not a success: {}", fmt::join(report.failures, "; "));
  std::cout << fmt::format("{}: {}, {}/{} objects delivered, tracking rms {:.3f}/{:.3f} m\n",
                           report.scenario, report.success ? "success" : "failed",
                           report.objects_delivered, report.objects_total, report.left.rms_m,
                           report.right.rms_m);
  std::cout << "report: " << (out / "report.json").string() << "\n";
  return report.success ? app::kExitOk : app::kExitFailed;
}

}  // namespace

int run_demo(const DemoOptions& options) {
  auto log = log::get("demo");
  options.validate();  // std::invalid_argument -> exit 2 with its line
  core::Scenario scenario;
  fs::path scenario_file;
  try {
    scenario_file = find_scenario(options.scenario);
    scenario = core::load_scenario(scenario_file);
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
  const int domain = options.domain ? app::resolve_domain(options.domain) : claim->id();
  log->info("{}: DDS domain {}, output in {}", scenario.name, domain, out.string());

  DemoReport report;
  report.scenario = scenario.name;
  report.controller = options.controller;
  report.objects_total = static_cast<int>(scenario.objects.size());

  Stack stack(program_dir(), out, domain);
  MissionMonitor monitor(domain);
  Mission mission(monitor, stack, domain, scenario.name, options);

  // 1. Plan on the planning service, as an operator's laptop would.
  const core::Plan plan = mission.plan(scenario);
  report.plan_status = plan.status;
  report.plan_N = static_cast<int>(plan.left.size());
  report.plan_cost_total = plan.cost.total;
  report.planning_s = plan.timing.total;
  report.net_length = plan.net_length;
  if (!plan.left.empty()) {
    core::save_plan(plan, out / "plan.json");
    try {
      core::plot_plan(scenario, &plan, out / "plan.png");
    } catch (const core::PlotError& e) {
      log->warn("plan plot: {}", e.what());
    }
  }
  if (plan.status != core::PlanStatus::kOk) {
    report.failures.push_back(fmt::format("plan {}{}", core::to_string(report.plan_status),
                                          plan.message.empty() ? "" : ": " + plan.message));
    mission.publish_final(MissionPhase::kFailed, report.failures.back());
    stack.stop(std::chrono::seconds(5));  // each, in order
    return finish(stack, report, out);
  }

  // 2-4. Start the stack, publish the plan, follow it to its end or a fault.
  const MissionOutcome outcome = mission.execute(scenario_file, plan);
  stack.stop(std::chrono::seconds(5));  // each, in order
  report.duration_s = outcome.duration_s;
  for (const auto& f : outcome.failures) report.failures.push_back(f);

  // 5. What really happened, from the simulator's own record.
  if (outcome.timing.started) analyse_trace(stack, scenario, plan, outcome.timing, out, report);
  judge(report);
  return finish(stack, report, out);
}

}  // namespace duo::cli::demo
