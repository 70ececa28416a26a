// duo topic pub TOPIC TYPE [YAML]: as ros2 topic pub, a message of one of our types built from
// YAML (message/yaml_reader.*: defaults for what is not given, `now` stamps, `seq` numbers),
// serialized as Fast DDS would (message/cdr_writer.*) and sent on a raw writer under the type's
// DDS name, so any reader of that type takes it as its own publisher's.

#include <chrono>
#include <iostream>
#include <string>

#include "command.hpp"
#include "duo/message/cdr_writer.hpp"
#include "duo/message/yaml_reader.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"

namespace duo::cli {
namespace {

services::QosProfile pub_qos(const std::string& name) {
  if (name == "sensor") return services::QosProfile::sensor(10);
  if (name == "latched") return services::QosProfile::latched(1);
  return services::QosProfile::reliable(10);
}

int list_types() {
  for (const message::Schema* s : message::all_schemas()) std::cout << s->ros_name << "\n";
  return app::kExitOk;
}

}  // namespace

CLI::App* add_topic_pub(CLI::App& topic, TopicPubArgs& args) {
  CLI::App* pub =
      topic.add_subcommand("pub", "Publish messages built from YAML, as ros2 topic pub");
  pub->add_option("TOPIC", args.topic, "The topic name, e.g. /duo/left/wheel_torque");
  pub->add_option("TYPE", args.type,
                  "The message type: duo_msgs/msg/WheelTorque, duo_msgs/WheelTorque or its DDS "
                  "name");
  pub->add_option("YAML", args.yaml,
                  "The fields to set, e.g. '{left: 0.1, right: 0.1}' (default: all defaults); "
                  "a Time field 'now' is each message's send time, a Header 'auto' its stamp");
  pub->add_option("-r,--rate", args.rate, "Messages per second (default 1)")
      ->check(app::number_in(config::Rule::above_up_to(0, 10000), "Hz"));
  auto* times = pub->add_option("-t,--times", args.times, "Publish this many, then exit 0")
                    ->check(app::number_in(config::Rule::in(1, 1000000000)));
  pub->add_flag("-1,--once", args.once, "Publish one message, then exit 0")->excludes(times);
  pub->add_option("--qos", args.qos,
                  "reliable (reliable, volatile, keep last 10; default), sensor (best effort, "
                  "keep last 10) or latched (reliable, transient local, keep last 1)")
      ->check(CLI::IsMember({"reliable", "sensor", "latched"}));
  pub->add_option("--wait", args.wait,
                  "With --times or --once: seconds to wait for a subscriber before the first "
                  "message (default 5)")
      ->check(app::number_in(config::Rule::in(0, kMaxTimeout), "s"));
  pub->add_flag("--list-types", args.list_types, "List the message types it knows, then exit");
  return pub;
}

int topic_pub(const TopicPubArgs& args, const app::CommonOptions& common) {
  if (args.list_types) return list_types();
  if (args.topic.empty() || args.type.empty()) {
    std::cerr << app::error_line("duo topic pub needs TOPIC and TYPE (duo topic pub --help)")
              << "\n";
    return app::kExitBadInput;
  }
  const message::Schema* schema = message::find_message_type(args.type);
  if (!schema) {
    std::cerr << app::error_line("unknown message type '" + args.type +
                                 "': not one of our types (duo topic pub --list-types lists "
                                 "them, e.g. geometry_msgs/msg/PoseStamped)")
              << "\n";
    return app::kExitBadInput;
  }
  message::MessageTemplate tmpl;
  try {
    tmpl = message::read_message(*schema, args.yaml);
    // A value the schema cannot carry is refused here, before any participant exists.
    (void)message::encode(*schema, tmpl.make(1, 0, 0));
  } catch (const std::exception& e) {  // YamlError, EncodeError: one line naming the path
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitBadInput;
  }
  const std::string topic = absolute_graph_name(args.topic);
  const int times = args.once ? 1 : args.times;

  services::Node node("_duo_topic_pub", "/duo", app::resolve_domain(common.domain));
  auto pub = node.create_raw_publisher(topic, schema->dds_name, pub_qos(args.qos));
  app::install_signal_handlers();
  using Clock = std::chrono::steady_clock;
  const auto to_ms = [](Clock::duration d) {
    return std::chrono::duration_cast<std::chrono::milliseconds>(d);
  };
  // A bounded run's first messages would go to whoever has matched so far (nobody, so soon
  // after start): wait for a subscriber first, as ros2 topic pub -w does, up to --wait.
  if (times > 0) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(args.wait);
    while (!pub->wait_for_subscribers(1, std::chrono::milliseconds(50))) {
      if (app::shutdown_requested()) return app::kExitOk;
      if (Clock::now() >= deadline) {
        std::cerr << "no subscriber on " << topic << " within " << args.wait
                  << " s: publishing anyway\n";
        break;
      }
    }
  }
  std::cout << "publisher: beginning loop" << std::endl;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / args.rate));
  auto next = Clock::now();
  for (std::uint64_t n = 1; times == 0 || n <= static_cast<std::uint64_t>(times); ++n) {
    const auto stamp = services::now_stamp();
    const message::Value value = tmpl.make(n, stamp.sec(), stamp.nanosec());
    std::cout << "publishing #" << n << ": " << message::flow_yaml(value) << std::endl;
    pub->write(message::encode(*schema, value));
    if (times > 0 && n == static_cast<std::uint64_t>(times)) break;
    next += period;
    if (app::wait_for_shutdown(
            std::max(to_ms(next - Clock::now()), std::chrono::milliseconds(0)))) {
      break;
    }
  }
  // A reliable reader that matched late asks for what it missed on the next heartbeat.
  if (!pub->wait_for_acknowledgments(std::chrono::seconds(2))) {
    std::cerr << "not every subscriber acknowledged the messages on " << topic << "\n";
  }
  return app::kExitOk;
}

}  // namespace duo::cli
