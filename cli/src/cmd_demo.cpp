// duo demo [SCENARIO] [--controller mrac|model] [--pose lidar|truth] [--out DIR] [--compare]
// [--runs K] [--speed X]: the main job of ../shared/spec/cli.md. The work is in demo/
// (docs/demo.md); this file is its command line.
#include <memory>

#include "command.hpp"
#include "demo/demo.hpp"

namespace duo::cli {

Command add_demo_command(CLI::App& duo, const app::CommonOptions& common) {
  auto options = std::make_shared<demo::DemoOptions>();
  CLI::App* app = duo.add_subcommand(
      "demo",
      "The main job: plan a scenario, run it on the simulator through the bridges and "
      "controllers, write report.json, plots and logs (exit 0 success, 1 failed, 2 bad input)");
  app->add_option("SCENARIO", options->scenario,
                  "The scenario file (default scenarios/lab-8.yaml)");
  CLI::Option* controller =
      app->add_option("--controller", options->controller, "The controllers' law: mrac | model");
  app->add_flag("--compare", options->compare,
                "Run the plan with mrac, then with model, each on a fresh simulator; write "
                "summary.json, a table and overlay.png")
      ->excludes(controller);
  app->add_option("--runs", options->runs,
                  "Run the plan K times (1 to 20), each on a fresh simulator; with K > 1 (or "
                  "--compare) each run goes to DIR/<controller>-<k>/ and summary.json, a table "
                  "and overlay.png are written");
  app->add_option("--pose", options->pose,
                  "Where the poses come from: lidar (a duo-localizer per robot on the "
                  "simulator's scanners, the default) | truth (the simulator's ground truth)");
  app->add_option("--out", options->out,
                  "Directory for report.json, plots and logs (default demo-out)");
  app->add_option("--speed", options->speed,
                  "Simulation speed; only 1 (real time) closes the loop");
  return {app, [options, &common] {
            options->domain = common.domain;
            return demo::run_demo(*options);
          }};
}

}  // namespace duo::cli
