// duo topic echo TOPIC [--once] [--field a.b] [--csv] [--no-arr]: a raw subscription to TOPIC of
// the type its writers declare, each sample decoded by the schema of that type (message/) and
// printed as ros2 topic echo prints it. A type that is not one of ours prints one line per
// sample with its name and size.

#include <fmt/format.h>

#include <atomic>
#include <iostream>
#include <memory>
#include <mutex>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/message/cdr_reader.hpp"
#include "duo/message/printer.hpp"
#include "duo/services/node.hpp"

namespace duo::cli {
namespace {

struct EchoArgs {
  std::string topic;
  bool once{false};
  std::string field;
  bool csv{false};
  bool no_arr{false};
  bool full_length{false};
  std::size_t truncate_length{128};
  double wait{2.0};
};

int echo(const EchoArgs& args, const CLI::App& app, const app::CommonOptions& common) {
  const std::string topic = absolute_graph_name(args.topic);
  const auto found = discover_graph(args.wait, common);
  const auto seen = topic_writers(found.graph, topic);
  if (!seen) return not_seen("topic", topic, found, args.wait);

  const message::Schema* schema = message::find_schema(seen->type);
  message::FieldPath path;
  path.schema = schema;
  if (app.count("--field") > 0) {
    if (!schema) {
      std::cerr << app::error_line(fmt::format("--field {}: {} is not one of our types",
                                               input::printable(args.field, 80), seen->type))
                << "\n";
      return app::kExitBadInput;
    }
    auto resolved = message::resolve_field_path(*schema, args.field);
    if (auto* why = std::get_if<std::string>(&resolved)) {
      std::cerr << app::error_line(*why) << "\n";
      return app::kExitBadInput;
    }
    path = std::get<message::FieldPath>(resolved);
  }
  message::PrintOptions options;
  options.no_arr = args.no_arr;
  if (args.full_length) {
    options.truncate_length.reset();
  } else {
    options.truncate_length = args.truncate_length;
  }

  // As ros2 topic echo, a word when the writers disagree: the reader takes the weaker QoS.
  if (seen->reliable > 0 && seen->reliable < seen->writers) {
    std::cerr << "Some, but not all, publishers are offering reliable; subscribing best effort "
                 "to hear all of them\n";
  }
  if (seen->transient_local > 0 && seen->transient_local < seen->writers) {
    std::cerr << "Some, but not all, publishers are offering transient local; subscribing "
                 "volatile to hear all of them\n";
  }
  std::mutex out;
  std::atomic<bool> done{false};
  services::Node node("_duo_topic", "/duo", found.domain);
  auto sub = node.create_raw_subscription(
      topic, seen->type, seen->qos(), [&](const services::RawMessage& m) {
        if (done) return;
        std::string text;
        bool printed = true;
        if (!schema) {
          // Named by its DDS type, as discovery gave it: nothing here knows its layout.
          text = fmt::format("<{}: not one of our types, {} bytes>\n", seen->type, m.cdr.size());
        } else {
          try {
            text = message::echo_text(message::decode(*schema, m.cdr), path, args.csv, options);
          } catch (const message::DecodeError& e) {
            text = app::error_line(fmt::format("a sample of {} bytes is not a valid {}: {}",
                                               m.cdr.size(), schema->ros_name, e.what())) +
                   "\n";
            printed = false;
          }
        }
        std::lock_guard lock(out);
        if (done) return;
        (printed ? std::cout : std::cerr) << text << std::flush;
        if (printed && args.once) {
          done = true;
          app::request_shutdown();
        }
      });
  app::install_signal_handlers();
  while (!app::wait_for_shutdown(std::chrono::seconds(1))) {
  }
  std::lock_guard lock(out);  // no callback half way through a line when the node goes
  done = true;
  return app::kExitOk;
}

}  // namespace

std::optional<TopicWriters> topic_writers(const services::GraphSnapshot& graph,
                                          const std::string& topic) {
  const std::string dds_topic = services::topic_to_dds(topic);
  TopicWriters w;
  bool any = false;
  for (const auto& e : graph.endpoints) {
    if (e.topic != dds_topic) continue;
    any = true;
    if (!e.writer) {
      // A reader's type is the best guess while no writer is seen.
      if (w.type.empty()) w.type = e.type;
      continue;
    }
    if (w.writers == 0) w.type = e.type;
    ++w.writers;
    w.reliable += e.reliable ? 1 : 0;
    w.transient_local += e.transient_local ? 1 : 0;
  }
  if (!any) return std::nullopt;
  return w;
}

services::QosProfile TopicWriters::qos() const {
  // As ros2 topic echo's choose_qos: sensor data (best effort, volatile, keep last 5), made
  // reliable when every writer is, transient local when every writer is (a latched topic's
  // last sample then arrives); with no writer seen yet, sensor data as it is.
  auto qos = services::QosProfile::sensor(5);
  if (writers > 0 && reliable == writers) {
    qos.reliability = services::QosProfile::Reliability::kReliable;
  }
  if (writers > 0 && transient_local == writers) {
    qos.durability = services::QosProfile::Durability::kTransientLocal;
  }
  return qos;
}

Command add_topic_echo_command(CLI::App& topic, const app::CommonOptions& common) {
  auto args = std::make_shared<EchoArgs>();
  CLI::App* app = topic.add_subcommand("echo", "Print a topic's messages, as ros2 topic echo");
  app->add_option("TOPIC", args->topic, "The topic name, e.g. /duo/left/odom")->required();
  app->add_flag("--once", args->once, "Print the first message received, then exit 0");
  app->add_option("--field", args->field,
                  "Print only this field of each message, e.g. pose.pose.position");
  app->add_flag("--csv", args->csv, "Each message as one line of comma-separated values");
  app->add_flag("--no-arr", args->no_arr, "Arrays and sequences as their type and length");
  app->add_flag("-f,--full-length", args->full_length,
                "Print strings and lists whole (default: cut after --truncate-length)");
  app->add_option("-l,--truncate-length", args->truncate_length,
                  "Cut strings and lists after this many characters or elements (default 128)")
      ->check(app::number_in(config::Rule::in(0, 1000000000)));
  add_discovery_wait_option(*app, args->wait);
  return {app, [args, app, &common] { return echo(*args, *app, common); }};
}

}  // namespace duo::cli
