// The discovery window of the graph commands (duo topic list|info, duo node list|info).
#include <fmt/format.h>

#include <iostream>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/services/node.hpp"

namespace duo::cli {

Discovered discover_graph(double wait_s, const app::CommonOptions& common) {
  // A hidden name (leading '_', as ros2cli's own nodes): `duo node list` leaves it out.
  services::Node node("_duo_graph", "/duo", app::resolve_domain(common.domain));
  // Discovery takes a moment: collect what arrives within the window, as `duo service list`.
  app::install_signal_handlers();
  app::wait_for_shutdown(std::chrono::milliseconds(static_cast<long>(wait_s * 1000)));
  return {node.graph(), node.domain_id()};
}

void add_discovery_wait_option(CLI::App& command, double& wait_s) {
  command.add_option("--wait", wait_s, "Seconds to listen for discovery (default 2)")
      ->check(app::number_in(config::Rule::above_up_to(0, kMaxTimeout), "s"));
}

std::string absolute_graph_name(const std::string& name) {
  return name.rfind('/', 0) == 0 ? name : "/" + name;
}

int not_seen(const std::string& kind, const std::string& name, const Discovered& found,
             double wait_s) {
  std::cerr << app::error_line(fmt::format("{} {}: not seen on domain {} within {:g} s", kind,
                                           input::printable(name, 80), found.domain, wait_s))
            << "\n";
  return app::kExitFailed;
}

}  // namespace duo::cli
