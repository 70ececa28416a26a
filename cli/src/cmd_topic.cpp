// duo topic list [-t] | info TOPIC [-v] | hz|bw TOPIC (cmd_topic_rate.cpp): the ROS topics on the
// domain, as ros2cli shows them, from what our own participant discovers (any DDS implementation's
// endpoints count).

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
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
  const std::string topic = absolute_graph_name(args.topic);
  const auto found = discover_graph(args.wait, common);
  const auto out = graph::format_topic_info(found.graph, topic, args.verbose);
  if (!out) return not_seen("topic", topic, found, args.wait);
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
  auto hz_args = std::make_shared<TopicRateArgs>();
  hz_args->window = 10000;
  auto bw_args = std::make_shared<TopicRateArgs>();
  bw_args->bandwidth = true;
  bw_args->window = 100;
  CLI::App* hz = app->add_subcommand("hz", "A topic's publishing rate, as ros2 topic hz");
  CLI::App* bw = app->add_subcommand("bw", "A topic's bandwidth, as ros2 topic bw");
  for (auto [sub, rate] : {std::pair{hz, hz_args}, std::pair{bw, bw_args}}) {
    sub->add_option("TOPIC", rate->topic, "The topic name, e.g. /duo/left/odom")->required();
    sub->add_option("--window", rate->window,
                    rate->bandwidth ? "Messages to average over (default 100)"
                                    : "Arrival periods to average over (default 10000)")
        ->check(app::number_in(config::Rule::in(1, 1000000)));
    sub->add_option("--count", rate->count, "Print this many reports, then exit 0")
        ->check(app::number_in(config::Rule::in(1, 1000000)));
    add_discovery_wait_option(*sub, rate->wait);
  }
  const Command echo = add_topic_echo_command(*app, common);
  const Command delay = add_topic_delay_command(*app, common);
  auto pub_args = std::make_shared<TopicPubArgs>();
  CLI::App* pub = add_topic_pub(*app, *pub_args);
  for (CLI::App* sub : {list, info}) {
    add_discovery_wait_option(*sub, args->wait);
  }
  return {
      app,
      [args, hz_args, bw_args, pub_args, list, info, hz, bw, echo, delay, pub, &common]() -> int {
        if (list->parsed()) return list_topics(*args, common);
        if (info->parsed()) return topic_info(*args, common);
        if (hz->parsed()) return topic_rate(*hz_args, common);
        if (bw->parsed()) return topic_rate(*bw_args, common);
        if (echo.app->parsed()) return echo.run();
        if (delay.app->parsed()) return delay.run();
        if (pub->parsed()) return topic_pub(*pub_args, common);
        return app::kExitBadInput;
      }};
}

}  // namespace duo::cli
