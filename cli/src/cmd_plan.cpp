// duo plan SCENARIO: plans in this process (the planner library) and prints a summary; see
// ../shared/spec/cli.md. Progress goes to stderr through the "planner" logger, at most a few
// lines a second, so `--log-level warn` silences it.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/core/plot.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/planner.hpp"
#include "duo/planner_service/remote_client.hpp"

namespace duo::cli {

namespace {

struct PlanArgs {
  std::string scenario;
  std::string out;
  std::string plot;
  std::string net_length;  // METRES or "auto"; empty = the scenario's
  std::optional<int> N;
  std::string expansion;
  bool remote{false};
  double timeout{60.0};
  std::optional<int> domain;      // the common --domain, copied when the command runs
  std::string robot_description;  // its radius is the default of the scenario's robot.radius
};

// Applies the command-line overrides, then re-runs the scenario rules (a shorter net may
// now be narrower than a circle). Throws ScenarioError or std::invalid_argument.
void apply_overrides(const PlanArgs& args, core::Scenario& s) {
  if (!args.net_length.empty()) {
    if (args.net_length == "auto") {
      s.net.length.reset();
    } else {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(args.net_length, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != args.net_length.size() || !std::isfinite(v)) {
        throw std::invalid_argument("--net-length: expected metres or 'auto', got '" +
                                    input::printable(args.net_length, 40) + "'");
      }
      s.net.length = v;  // its range (above the robots' width, within the map) is the scenario's
    }
  }
  if (args.N) s.planner.N = *args.N;  // its range: --N's check
  if (!args.expansion.empty()) {
    const auto e = config::enum_from_name<core::ExpansionCost>(args.expansion);
    if (!e) {
      throw std::invalid_argument("--expansion: expected one of " +
                                  config::enum_names<core::ExpansionCost>() + ", got '" +
                                  input::printable(args.expansion, 40) + "'");
    }
    s.planner.expansion = *e;
  }
  core::validate_and_finish(s, s.source.filename().string());
  // This process plans with the planner's own limits: a scenario needing more points than they
  // allow is refused now, as bad input, rather than after the centerline.
  const int max_N = planner::PlanLimits{}.max_N;
  if (!args.remote && s.planner.N && *s.planner.N > max_N) {
    throw std::invalid_argument(
        s.source.filename().string() + ": planner.N: " + std::to_string(*s.planner.N) +
        " points, more than the " + std::to_string(max_N) + " duo plan plans in this process");
  }
}

void print_summary(const core::Plan& p) {
  // The message may come from the planning service over DDS: shown escaped, as any input.
  std::cout << fmt::format("{}: {}", input::printable(p.scenario), core::to_string(p.status));
  if (!p.message.empty()) std::cout << " (" << input::printable(p.message, 400) << ")";
  std::cout << "\n";
  if (p.left.empty()) return;
  std::cout << fmt::format(
      "  net length {:.3f} m (d_min {:.3f}, d_rest {:.3f}), N = {}, step {:.2f} s\n", p.net_length,
      p.d_min, p.d_rest, p.left.size(), p.step_time);
  std::cout << fmt::format(
      "  cost total {:.1f}: smooth {:.1f}, dist {:.1f}, obs {:.1f}, expansion {:.1f}\n",
      p.cost.total, p.cost.smooth, p.cost.dist, p.cost.obs, p.cost.expansion);
  std::cout << fmt::format("  time {:.3f} s: centerline {:.3f}, baseline {:.3f}, optimize {:.3f}\n",
                           p.timing.total, p.timing.centerline, p.timing.baseline,
                           p.timing.optimize);
  if (!p.net_search.empty()) {
    std::cout << "  net search:";
    for (const auto& e : p.net_search) {
      std::cout << fmt::format(" {:.3f} m {} {:.1f};", e.net_length,
                               e.feasible ? "ok" : "infeasible", e.total);
    }
    std::cout << "\n";
  }
  for (const auto& v : p.violations) {
    std::cout << "  check " << core::check_number(v.check) << " (" << core::to_string(v.check)
              << ")" << (v.robot ? " " + *v.robot : "")
              << (v.index >= 0 ? " [" + std::to_string(v.index) + "]" : "") << ": "
              << input::printable(v.detail, 400) << "\n";
  }
}

// The same ending for a local and a remote plan: summary, plan file, plot, exit code.
int finish(const PlanArgs& args, const core::Scenario& scenario, const core::Plan& plan) {
  print_summary(plan);
  if (!args.out.empty()) core::save_plan(plan, args.out);
  if (!args.plot.empty()) core::plot_plan(scenario, plan.left.empty() ? nullptr : &plan, args.plot);
  return core::exit_code(plan.status);
}

// Plans on the planning service, printing its progress on stderr as it comes (as Nav2's
// feedback); Ctrl-C cancels the request on the server.
core::Plan plan_remotely(const core::Scenario& scenario, double timeout_s, int domain) {
  auto log = log::get("planner");
  planner_service::RemoteOptions o;
  o.domain_id = domain;
  o.timeout = std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  o.on_progress = [log](const planner_service::RemoteProgress& p) {
    log->info("remote {}: iteration {}, cost {:.1f}, {:.1f} s", p.stage, p.iteration, p.cost,
              p.elapsed_s);
  };
  o.should_cancel = [] { return app::shutdown_requested(); };
  log->info("waiting for the planning service on /duo/plan (domain {})", domain);
  return planner_service::plan_remote(scenario, o);
}

int run_plan(const PlanArgs& args) {
  auto log = log::get("planner");
  core::Scenario scenario;
  try {
    scenario = core::load_scenario(args.scenario, load_robot_description(args.robot_description));
    apply_overrides(args, scenario);
  } catch (const core::ScenarioError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  }
  if (!args.plot.empty()) {
    // Refuse a bad plot name before planning rather than after.
    const std::string ext = std::filesystem::path(args.plot).extension().string();
    std::string lower;
    for (char c : ext) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower != ".svg" && lower != ".png") {
      std::cerr << app::error_line("--plot: expected a .svg or .png file, got '" +
                                   input::printable(args.plot) + "'")
                << "\n";
      return app::kExitBadInput;
    }
  }
  // From here Ctrl-C cancels the plan (locally or on the service): both poll for it. Until
  // here (reading the scenario) it ends the program at once.
  app::install_signal_handlers();
  if (args.remote) {
    core::Plan plan;
    try {
      plan = plan_remotely(scenario, args.timeout, app::resolve_domain(args.domain));
    } catch (const planner_service::NoService& e) {
      std::cerr << app::error_line(e.what()) << "\n";
      return app::kExitBadInput;
    }
    return finish(args, scenario, plan);
  }
  planner::PlanRequestOptions options;
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  options.on_progress = [log, last](const planner::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool milestone = p.stage != planner::Stage::kOptimize;
    if (!milestone && now - *last < std::chrono::milliseconds(500)) return;
    *last = now;
    log->info("{}: net {:.3f} m, iteration {}, cost {:.1f}, {:.1f} s", planner::to_string(p.stage),
              p.net_length, p.iteration, p.cost, p.elapsed_s);
  };
  options.is_cancelled = [] { return app::shutdown_requested(); };
  return finish(args, scenario, planner::plan(scenario, options));
}

}  // namespace

int run_remote_plan(const std::string& scenario, const std::string& out, const std::string& plot,
                    double timeout_s, std::optional<int> domain) {
  PlanArgs args;
  args.scenario = scenario;
  args.out = out;
  args.plot = plot;
  args.remote = true;
  args.timeout = timeout_s;
  args.domain = domain;
  return run_plan(args);
}

Command add_plan_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* app = duo.add_subcommand("plan",
                                     "Plan a scenario: exit 0 for an ok plan, 1 when infeasible, "
                                     "2 on bad input or a refused task");
  app->add_option("SCENARIO", args->scenario, "The scenario file (YAML)")->required();
  app->add_option("--out", args->out, "Write the plan (JSON of plan.md) to this file")
      ->check(app::output_file());
  app::add_robot_description_option(*app, args->robot_description);
  app->add_option("--plot", args->plot, "Draw the plan to this .svg or .png file")
      ->check(app::output_file());
  app->add_option("--net-length", args->net_length,
                  "Net length d_max in metres (within the map's diagonal), or 'auto'");
  app->add_option("--N", args->N, "Points per robot trajectory")
      ->check(app::number_in(config::Rule::in(5, core::kMaxPoints)));
  app->add_option("--expansion", args->expansion, "Expansion cost: u_shape | none | fixed");
  app->add_flag("--remote", args->remote, "Ask the planning service over DDS");
  app->add_option("--timeout", args->timeout, "With --remote: seconds to wait for the reply")
      ->check(app::number_in(config::Rule::above_up_to(0, kMaxTimeout), "s"));
  return {app, [args, &common] {
            args->domain = common.domain;
            return run_plan(*args);
          }};
}

}  // namespace duo::cli
