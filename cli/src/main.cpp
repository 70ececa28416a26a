// duo: the operator's tool (../shared/spec/cli.md).
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "duo/common/config.hpp"
#include "duo/common/log.hpp"

namespace {

//! duo's own config file (--config): the common options, which are its whole configuration,
//! so that what --print-config prints reads back. A flag given on the command line wins.
struct DuoConfig {
  std::optional<int> domain;  // auto: DUO_DOMAIN_ID, else ROS_DOMAIN_ID, else 0
  std::string log_level{"info"};

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("domain", domain, "", Rule::in(0, 232), "DDS domain id; auto: the environment's");
    a.field("log_level", log_level, "",
            Rule::one_of({"trace", "debug", "info", "warn", "error", "off"}), "");
  }
};

//! defaults <- --config FILE <- the flags. Throws config::ConfigError for a bad file.
void apply_config_file(const CLI::App& duo, duo::app::CommonOptions& common) {
  if (common.config.empty()) return;
  const auto file = duo::config::read_file<DuoConfig>(common.config);
  if (!common.domain) common.domain = file.domain;
  if (duo.count("--log-level") == 0) {
    common.log_level = file.log_level;
    duo::log::set_level(common.log_level);
  }
}

std::string effective_yaml(const duo::app::CommonOptions& common) {
  DuoConfig c;
  c.domain = duo::app::resolve_domain(common.domain);
  c.log_level = common.log_level;
  return duo::config::to_yaml(c);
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
      duo::cli::add_check_command(duo, common),    duo::cli::add_demo_command(duo, common),
      duo::cli::add_plan_command(duo, common),     duo::cli::add_plot_command(duo, common),
      duo::cli::add_service_command(duo, common),  duo::cli::add_mission_command(duo, common),
      duo::cli::add_record_command(duo, common),   duo::cli::add_stop_command(duo, common),
      duo::cli::add_sim_command(duo, common),      duo::cli::add_topic_command(duo, common),
      duo::cli::add_node_command(duo, common),     duo::cli::add_status_command(duo, common),
      duo::cli::add_security_command(duo, common),
  };

  return duo::app::run(duo, argc, argv, common, [&] {
    apply_config_file(duo, common);
    duo::app::set_default_identity("operator");
    if (duo::app::print_config(duo, common, effective_yaml(common))) return duo::app::kExitOk;
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    std::cerr << duo::app::error_line("duo: a subcommand is required") << "\n" << duo.help();
    return duo::app::kExitBadInput;
  });
}
