// duo check SCENARIO PLAN.json: the feasibility checks of plan.md on an existing plan.
#include <iostream>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/core/scenario.hpp"

namespace duo::cli {
namespace {

struct CheckArgs {
  std::string scenario;
  std::string plan;
};

int run_check(const CheckArgs& args) {
  const auto log = log::get("duo");
  core::Scenario scenario;
  core::Plan plan;
  try {
    scenario = core::load_scenario(args.scenario);
    plan = core::load_plan(args.plan);
  } catch (const core::ScenarioError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  } catch (const core::PlanFileError& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  }
  if (plan.left.empty()) {
    std::cerr << app::error_line(input::printable(args.plan) +
                                 ": has no trajectories to check (status " +
                                 core::to_string(plan.status) +
                                 (plan.message.empty() ? "" : ": " + plan.message) + ")")
              << "\n";
    return app::kExitBadInput;
  }
  if (plan.scenario != scenario.name) {
    log->warn("{} is a plan for scenario '{}', checked here against '{}'", args.plan, plan.scenario,
              scenario.name);
  }
  const core::FeasibilityReport report = core::check_plan(scenario, plan);
  for (const auto& v : report.violations) std::cout << core::describe(v) << "\n";
  std::cout << (report.feasible ? "feasible" : "infeasible") << ": " << report.violations.size()
            << " violation" << (report.violations.size() == 1 ? "" : "s") << " in "
            << plan.left.size() << " points per robot, net " << plan.net_length << " m\n";
  if (plan.feasible != report.feasible) {
    log->warn("{} records checks.feasible = {}, the checks now say {}", args.plan, plan.feasible,
              report.feasible);
  }
  return report.feasible ? app::kExitOk : app::kExitFailed;
}

}  // namespace

Command add_check_command(CLI::App& duo, const app::CommonOptions& /*common*/) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* app = duo.add_subcommand("check",
                                     "Run the feasibility checks of plan.md on a plan; "
                                     "exit 0 when feasible, 1 when not, 2 on a bad file");
  app->add_option("SCENARIO", args->scenario, "The scenario file (YAML)")->required();
  app->add_option("PLAN", args->plan, "The plan file (JSON), as duo plan --out writes it")
      ->required();
  return {app, [args] { return run_check(*args); }};
}

}  // namespace duo::cli
