// duo topic delay TOPIC [--window N]: the age of each sample (its receive time on this machine's
// wall clock minus its stamp: header.stamp, or a duo_msgs type's top-level stamp), once a second
// as ros2 topic delay prints it. The statistics are message/delay.*.

#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <mutex>

#include "command.hpp"
#include "duo/message/cdr_reader.hpp"
#include "duo/message/delay.hpp"
#include "duo/services/node.hpp"

namespace duo::cli {
namespace {

struct DelayArgs {
  std::string topic;
  std::size_t window{10000};  // ros2's default
  int count{0};
  double wait{2.0};
};

int delay(const DelayArgs& args, const app::CommonOptions& common) {
  const std::string topic = absolute_graph_name(args.topic);
  const auto found = discover_graph(args.wait, common);
  const auto seen = topic_writers(found.graph, topic);
  if (!seen) return not_seen("topic", topic, found, args.wait);
  const message::Schema* schema = message::find_schema(seen->type);
  if (!schema) {
    std::cerr << app::error_line(fmt::format("topic {}: {} is not one of our types: no stamp to "
                                             "read",
                                             topic, seen->type))
              << "\n";
    return app::kExitBadInput;
  }
  const auto stamp = message::stamp_path(*schema);
  if (!stamp) {
    std::cerr << app::error_line(fmt::format("topic {}: {} has no header.stamp and no stamp", topic,
                                             schema->ros_name))
              << "\n";
    return app::kExitBadInput;
  }

  std::mutex mutex;
  message::DelayWindow window(args.window);
  services::Node node("_duo_topic", "/duo", found.domain);
  // Best effort, as ros2 topic delay (sensor data): it matches every writer.
  auto sub = node.create_raw_subscription(
      topic, seen->type, services::QosProfile::sensor(5), [&](const services::RawMessage& m) {
        const auto now = std::chrono::system_clock::now().time_since_epoch();
        try {
          const auto value = message::decode(*schema, m.cdr);
          std::lock_guard lock(mutex);
          window.add(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count(),
                     message::stamp_ns(value, *stamp));
        } catch (const message::DecodeError& e) {
          std::cerr << app::error_line(fmt::format("a sample of {} bytes is not a valid {}: {}",
                                                   m.cdr.size(), schema->ros_name, e.what()))
                    << "\n";
        }
      });

  std::uint64_t reported = 0;
  report_each_second(args.count, [&]() -> SecondReport {
    std::lock_guard lock(mutex);
    const auto stats = window.stats();
    if (!stats) return {};  // as ros2: nothing before the first age
    if (window.counted() == reported) return {"no new messages\n", false};
    reported = window.counted();
    return {message::format_delay(*stats)};
  });
  return app::kExitOk;
}

}  // namespace

Command add_topic_delay_command(CLI::App& topic, const app::CommonOptions& common) {
  auto args = std::make_shared<DelayArgs>();
  CLI::App* app = topic.add_subcommand("delay", "The age of a topic's stamps, as ros2 topic delay");
  app->add_option("TOPIC", args->topic, "The topic name, e.g. /duo/left/odom")->required();
  app->add_option("-w,--window", args->window, "Ages to average over (default 10000)")
      ->check(app::number_in(config::Rule::in(1, 1000000)));
  app->add_option("--count", args->count, "Print this many reports, then exit 0")
      ->check(app::number_in(config::Rule::in(1, 1000000)));
  add_discovery_wait_option(*app, args->wait);
  return {app, [args, &common] { return delay(*args, common); }};
}

}  // namespace duo::cli
