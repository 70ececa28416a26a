// duo plot SCENARIO PLAN.json FILE.svg|FILE.png: draws an existing plan over its scenario.
#include <iostream>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/core/plot.hpp"
#include "duo/core/scenario.hpp"

namespace duo::cli {
namespace {

struct PlotArgs {
  std::string scenario;
  std::string plan;
  std::string out;
  core::PlotOptions options;
};

int run_plot(const PlotArgs& args) {
  core::Scenario scenario;
  core::Plan plan;
  try {
    args.options.validate();
    scenario = core::load_scenario(args.scenario);
    plan = core::load_plan(args.plan);
    // Mark what fails now, not what the file recorded when it was written.
    if (!plan.left.empty()) plan.violations = core::check_plan(scenario, plan).violations;
    core::plot_plan(scenario, &plan, args.out, args.options);
  } catch (const core::ScenarioError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  } catch (const core::PlanFileError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  } catch (const core::PlotError& e) {
    std::cerr << app::error_line(input::printable(args.out) + ": " + e.what()) << "\n";
    return app::kExitBadInput;
  }
  log::get("duo")->info("wrote {}", args.out);
  return app::kExitOk;
}

}  // namespace

Command add_plot_command(CLI::App& duo, const app::CommonOptions& /*common*/) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* app = duo.add_subcommand(
      "plot", "Draw a plan over its scenario (map, objects, trajectories, net) as SVG or PNG");
  app->add_option("SCENARIO", args->scenario, "The scenario file (YAML)")->required();
  app->add_option("PLAN", args->plan, "The plan file (JSON)")->required();
  app->add_option("FILE", args->out, "Output picture: FILE.svg or FILE.png")
      ->required()
      ->check(app::output_file());
  app->add_option("--chord-every", args->options.chord_every, "Draw the net chord every K points")
      ->capture_default_str();
  app->add_option("--scale", args->options.pixels_per_metre, "Pixels per metre")
      ->capture_default_str();
  app->add_option("--title", args->options.title, "Title (default: scenario, status, net)");
  return {app, [args] { return run_plot(*args); }};
}

}  // namespace duo::cli
