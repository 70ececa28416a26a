// The discovery window of the graph commands (duo topic list|info, duo node list|info).
#include "command.hpp"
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

}  // namespace duo::cli
