// duo: the operator's tool (../shared/spec/cli.md).
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"

namespace {

// duo reads no config file of its own: the common options are its whole configuration.
std::string common_options_yaml(const duo::app::CommonOptions& common) {
  return "domain: " + std::to_string(duo::app::resolve_domain(common.domain)) +
         "\nlog_level: " + common.log_level + "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App duo{"TetherDuo: plan, check, run and monitor the tethered robot duo", "duo"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(duo, common);
  duo.require_subcommand(0, 1);  // none only with --print-config (checked when run)
  duo.fallthrough();             // common options may follow the subcommand

  const std::vector<duo::cli::Command> commands = {
      // one line per subcommand (see command.hpp)
      duo::cli::add_check_command(duo, common),   duo::cli::add_demo_command(duo, common),
      duo::cli::add_plan_command(duo, common),    duo::cli::add_plot_command(duo, common),
      duo::cli::add_service_command(duo, common),
  };

  return duo::app::run(duo, argc, argv, common, [&] {
    if (duo::app::print_config(duo, common, common_options_yaml(common))) return duo::app::kExitOk;
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    std::cerr << duo::app::error_line("duo: a subcommand is required") << "\n" << duo.help();
    return duo::app::kExitBadInput;
  });
}
