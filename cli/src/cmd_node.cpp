// duo node list | info NODE: the nodes on the domain (named participants), as ros2cli shows
// them, and what each publishes, subscribes, serves and calls.

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "graph/graph_view.hpp"

namespace duo::cli {
namespace {

struct NodeArgs {
  double wait{2.0};  // seconds of discovery
  std::string node;
};

int list_nodes(const NodeArgs& args, const app::CommonOptions& common) {
  const auto found = discover_graph(args.wait, common);
  const auto nodes = graph::node_list(found.graph);
  if (nodes.empty()) {
    std::cerr << "no nodes found on domain " << found.domain << " within " << args.wait << " s\n";
    return app::kExitFailed;
  }
  for (const auto& n : nodes) std::cout << n << "\n";
  return app::kExitOk;
}

int node_info(const NodeArgs& args, const app::CommonOptions& common) {
  const std::string node = absolute_graph_name(args.node);
  const auto found = discover_graph(args.wait, common);
  const auto out = graph::format_node_info(found.graph, node);
  if (!out) return not_seen("node", node, found, args.wait);
  std::cout << *out;
  return app::kExitOk;
}

}  // namespace

Command add_node_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<NodeArgs>();
  CLI::App* app = duo.add_subcommand("node", "Nodes on the DDS domain");
  app->require_subcommand(1);
  CLI::App* list = app->add_subcommand("list", "List the nodes seen on the domain");
  CLI::App* info = app->add_subcommand("info", "A node's topics and services");
  info->add_option("NODE", args->node, "The node's fully qualified name, e.g. /duo/left/bridge")
      ->required();
  for (CLI::App* sub : {list, info}) {
    add_discovery_wait_option(*sub, args->wait);
  }
  return {app, [args, list, info, &common]() -> int {
            if (list->parsed()) return list_nodes(*args, common);
            if (info->parsed()) return node_info(*args, common);
            return app::kExitBadInput;
          }};
}

}  // namespace duo::cli
