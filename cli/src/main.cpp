// duo: the operator's tool (../shared/spec/cli.md).
#include <iostream>
#include <vector>

#include "command.hpp"

int main(int argc, char** argv) {
  CLI::App duo{"TetherDuo: plan, check, run and monitor the tethered robot duo", "duo"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(duo, common);
  duo.require_subcommand(1);
  duo.fallthrough();  // common options may follow the subcommand

  const std::vector<duo::cli::Command> commands = {
      // one line per subcommand (see command.hpp)
      duo::cli::add_check_command(duo, common),
      duo::cli::add_demo_command(duo, common),
      duo::cli::add_plan_command(duo, common),
      duo::cli::add_plot_command(duo, common),
      duo::cli::add_service_command(duo, common),
  };

  return duo::app::run(duo, argc, argv, common, [&] {
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    std::cerr << duo.help();
    return duo::app::kExitBadInput;
  });
}
