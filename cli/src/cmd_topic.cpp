// duo topic list [-t] | info TOPIC [-v]: the ROS topics on the domain, as ros2cli shows them,
// from what our own participant discovers (any DDS implementation's endpoints count).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "graph/graph_view.hpp"

namespace duo::cli {
namespace {

struct TopicArgs {
  double wait{2.0};  // seconds of discovery
  bool types{false};
  bool verbose{false};
  std::string topic;
};

int list_topics(const TopicArgs& args, const app::CommonOptions& common) {
  const auto found = discover_graph(args.wait, common);
  const std::string out = graph::format_topic_list(found.graph, args.types);
  if (out.empty()) {
    std::cerr << "no topics found on domain " << found.domain << " within " << args.wait << " s\n";
    return app::kExitFailed;
  }
  std::cout << out;
  return app::kExitOk;
}

int topic_info(const TopicArgs& args, const app::CommonOptions& common) {
  // A relative name is taken from the root, as ros2 topic info does from its own node.
  const std::string topic = args.topic.rfind('/', 0) == 0 ? args.topic : "/" + args.topic;
  const auto found = discover_graph(args.wait, common);
  const auto out = graph::format_topic_info(found.graph, topic, args.verbose);
  if (!out) {
    std::cerr << app::error_line(fmt::format("topic {}: not seen on domain {} within {:g} s",
                                             input::printable(topic, 80), found.domain, args.wait))
              << "\n";
    return app::kExitFailed;
  }
  std::cout << *out;
  return app::kExitOk;
}

}  // namespace

Command add_topic_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<TopicArgs>();
  CLI::App* app = duo.add_subcommand("topic", "Topics on the DDS domain");
  app->require_subcommand(1);
  CLI::App* list = app->add_subcommand("list", "List the ROS topics seen on the domain");
  list->add_flag("-t,--show-types", args->types, "Also show each topic's type");
  CLI::App* info = app->add_subcommand("info", "A topic's type, publishers and subscriptions");
  info->add_option("TOPIC", args->topic, "The topic name, e.g. /duo/left/odom")->required();
  info->add_flag("-v,--verbose", args->verbose, "Each endpoint's node, GID and QoS");
  for (CLI::App* sub : {list, info}) {
    sub->add_option("--wait", args->wait, "Seconds to listen for discovery")
        ->check(app::number_in(config::Rule::above_up_to(0, kMaxTimeout), "s"));
  }
  return {app, [args, list, info, &common]() -> int {
            if (list->parsed()) return list_topics(*args, common);
            if (info->parsed()) return topic_info(*args, common);
            return app::kExitBadInput;
          }};
}

}  // namespace duo::cli
