// duo mission run PLAN.json [--scenario S] [--start-in SECONDS] [--out DIR]
// duo mission status [--wait S]
// duo mission abort [--why TEXT]
// A mission on a running duo, from any machine on its domain (docs/operations.md). The work
// is in mission/ (the rules, DDS-free) and cli/src/mission/ (its DDS side).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "demo/environment.hpp"
#include "duo/common/app.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/core/scenario.hpp"
#include "mission/monitor.hpp"
#include "mission/runner.hpp"

namespace duo::cli {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct RunArgs {
  std::string plan;
  std::string scenario;
  double start_in{3.0};
  std::string out{"mission-out"};
};

struct StatusArgs {
  double wait{5.0};
};

struct AbortArgs {
  std::string why;
};

// The scenario to check the plan against: --scenario, else the one the plan names, looked up
// as the demo looks one up (scenarios/<name>.yaml). Sets `problem` when there is none.
std::optional<core::Scenario> scenario_for(const RunArgs& args, const core::Plan& plan,
                                           std::string& problem) {
  if (!args.scenario.empty()) return core::load_scenario(args.scenario);  // throws: exit 2
  try {
    return core::load_scenario(demo::find_scenario("scenarios/" + plan.scenario + ".yaml"));
  } catch (const std::exception&) {
    problem = fmt::format(
        "no scenario to check it against: the plan names '{}', and scenarios/{}.yaml is not "
        "found; give --scenario",
        input::printable(plan.scenario, 60), input::printable(plan.scenario, 60));
    return std::nullopt;
  }
}

int run_mission(const RunArgs& args, const app::CommonOptions& common) {
  auto log = log::get("mission");
  core::Plan plan;
  std::optional<core::Scenario> scenario;
  std::string scenario_problem;
  try {
    plan = core::load_plan(args.plan);
    scenario = scenario_for(args, plan, scenario_problem);
  } catch (const core::PlanFileError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  } catch (const core::ScenarioError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  }
  const fs::path out(args.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << app::error_line("--out " +
                                 input::path_message(out, "cannot be created: " + ec.message()))
              << "\n";
    return app::kExitBadInput;
  }
  app::install_signal_handlers();
  const int domain = app::resolve_domain(common.domain);
  log->info("plan {} ({} points, net {:.3f} m) on DDS domain {}, output in {}", args.plan,
            plan.left.size(), plan.net_length, domain, out.string());

  mission::MissionMonitor monitor(domain, "mission");
  mission::MissionHeartbeat heartbeat(monitor);
  heartbeat.set_scenario(plan.scenario);
  mission::MissionOptions options;
  options.rules.start_delay = args.start_in;
  options.rules.ack_margin = std::min(options.rules.ack_margin, args.start_in / 2);
  options.out = out;
  mission::MissionRunner runner(monitor, heartbeat, options);
  const mission::MissionResult result = runner.run(plan, scenario, scenario_problem);
  if (result.end == mission::MissionEnd::kRefused) {
    std::cerr << app::error_line("mission refused by its preflight: nothing was published") << "\n";
    return app::kExitBadInput;
  }
  save_report(result.report, out / "report.json");
  std::cout << fmt::format("plan {}: {}, tracking rms {:.3f}/{:.3f} m (max {:.3f}/{:.3f})\n",
                           result.report.plan_id, result.report.success ? "success" : "failed",
                           result.report.left.rms_m, result.report.right.rms_m,
                           result.report.left.max_m, result.report.right.max_m);
  for (const auto& f : result.report.failures) std::cout << "  " << f << "\n";
  std::cout << "report: " << (out / "report.json").string() << "\n";
  return result.report.success ? app::kExitOk : app::kExitFailed;
}

std::string robot_line(const char* robot, const mission::RobotView& r) {
  return fmt::format("{} {} err {:.3f} m (max {:.3f})", robot,
                     r.controller_state_text.empty() ? "?" : r.controller_state_text,
                     r.tracking_error, r.tracking_error_max);
}

int mission_status(const StatusArgs& args, const app::CommonOptions& common) {
  app::install_signal_handlers();
  const int domain = app::resolve_domain(common.domain);
  mission::MissionMonitor monitor(domain, "mission_status");
  const auto heard = [](const mission::MonitorSnapshot& s) { return s.mission.has_value(); };
  if (!monitor.wait_until(heard,
                          std::chrono::steady_clock::now() +
                              std::chrono::milliseconds(static_cast<long>(args.wait * 1000)))) {
    std::cerr << app::error_line(fmt::format(
                     "no mission on DDS domain {}: nothing on /duo/mission within {:.0f} s", domain,
                     args.wait))
              << "\n";
    return app::kExitFailed;
  }
  for (;;) {
    const mission::MonitorSnapshot s = monitor.snapshot();
    const auto& m = *s.mission;
    std::cout << fmt::format(
                     "{} plan {}: {} {:.1f} s ({:.0f} %)  {}  {}{}{}\n", m.scenario, m.plan_id,
                     duo::mission::to_string(m.state), m.elapsed, m.progress * 100,
                     robot_line("left", s.left), robot_line("right", s.right),
                     s.objects_seen
                         ? fmt::format("  objects in net {}/{}", m.objects_in_net, m.objects_total)
                         : "",
                     m.message.empty() ? "" : "  " + m.message)
              << std::flush;
    if (duo::mission::is_final(m.state)) {
      return m.state == duo::mission::MissionPhase::kDone ? app::kExitOk : app::kExitFailed;
    }
    if (duo::mission::age(s.mission_heard, s.taken) > 3.0) {
      std::cerr << app::error_line(
                       fmt::format("the mission client went silent: no /duo/mission for {:.1f} s",
                                   duo::mission::age(s.mission_heard, s.taken)))
                << "\n";
      return app::kExitFailed;
    }
    if (app::wait_for_shutdown(1s)) return app::kExitOk;  // the watcher stops; the mission not
  }
}

int mission_abort(const AbortArgs& args, const app::CommonOptions& common) {
  // The same path as `duo stop`: the latched stop for both robots, confirmed by their bridges.
  // The running mission client sees its controllers stop and ends `aborted`.
  return run_stop("",
                  args.why.empty()
                      ? fmt::format("mission aborted (duo mission abort on {})", host_name())
                      : args.why,
                  false, common);
}

}  // namespace

Command add_mission_command(CLI::App& duo, const app::CommonOptions& common) {
  CLI::App* app = duo.add_subcommand(
      "mission", "Run a plan on the running robots, follow a mission, or abort it");
  app->require_subcommand(1);
  auto run_args = std::make_shared<RunArgs>();
  CLI::App* run = app->add_subcommand(
      "run",
      "Preflight, start and follow a plan on the robots; write report.json, mission.mcap and "
      "the plots (exit 0 success, 1 failed, 2 refused)");
  run->add_option("PLAN", run_args->plan, "The plan file (JSON), as duo plan --out writes it")
      ->required()
      ->check(app::readable_file());
  run->add_option("--scenario", run_args->scenario,
                  "The scenario to check the plan against (default: scenarios/<its name>.yaml)")
      ->check(app::readable_file());
  run->add_option("--start-in", run_args->start_in,
                  "Seconds from the plan's publication to its common start (default 3)")
      ->check(app::number_in(config::Rule::in(1.5, 60), "s"));
  run->add_option("--out", run_args->out, "Directory for the report (default mission-out)")
      ->check(app::not_empty());
  auto status_args = std::make_shared<StatusArgs>();
  CLI::App* status =
      app->add_subcommand("status", "Follow the mission on the domain, whoever started it");
  status
      ->add_option("--wait", status_args->wait,
                   "Seconds to wait for a mission to be heard (default 5)")
      ->check(app::number_in(config::Rule::above_up_to(0, kMaxTimeout), "s"));
  auto abort_args = std::make_shared<AbortArgs>();
  CLI::App* abort = app->add_subcommand(
      "abort", "Stop the running mission: both robots stop, latched until duo stop --release");
  abort->add_option("--why", abort_args->why, "The reason, as the robots will report it");
  return {app, [=, &common] {
            if (run->parsed()) return run_mission(*run_args, common);
            if (status->parsed()) return mission_status(*status_args, common);
            return mission_abort(*abort_args, common);
          }};
}

}  // namespace duo::cli
