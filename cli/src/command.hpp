#pragma once
// The `duo` tool is a set of subcommands, one file each (cmd_<name>.cpp). Each adds itself to
// the top-level CLI::App and hands back what to run when it was the one chosen.

#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "duo/common/app.hpp"
#include "duo/services/graph.hpp"
#include "duo/services/qos.hpp"

namespace duo::cli {

//! The longest any command waits for a reply (--timeout, --wait): a day. Past it the number is
//! a typo, and its milliseconds would overflow the clock.
inline constexpr double kMaxTimeout = 86400;  // [s]

struct Command {
  CLI::App* app{nullptr};    // the subcommand (parsed when chosen)
  std::function<int()> run;  // returns the exit code of cli.md
};

// One function per subcommand. `common` holds the options every program takes.
Command add_check_command(CLI::App& duo, const app::CommonOptions& common);
Command add_demo_command(CLI::App& duo, const app::CommonOptions& common);
Command add_plan_command(CLI::App& duo, const app::CommonOptions& common);
Command add_plot_command(CLI::App& duo, const app::CommonOptions& common);
Command add_mission_command(CLI::App& duo, const app::CommonOptions& common);
Command add_record_command(CLI::App& duo, const app::CommonOptions& common);

Command add_service_command(CLI::App& duo, const app::CommonOptions& common);
Command add_topic_command(CLI::App& duo, const app::CommonOptions& common);
Command add_node_command(CLI::App& duo, const app::CommonOptions& common);
Command add_stop_command(CLI::App& duo, const app::CommonOptions& common);
Command add_sim_command(CLI::App& duo, const app::CommonOptions& common);
Command add_status_command(CLI::App& duo, const app::CommonOptions& common);
Command add_security_command(CLI::App& duo, const app::CommonOptions& common);

//! What a node of ours discovers on the domain within `wait_s` seconds (the graph commands'
//! window, as `duo service list`'s), and the domain it listened on.
struct Discovered {
  services::GraphSnapshot graph;
  int domain{0};
};
Discovered discover_graph(double wait_s, const app::CommonOptions& common);
//! The graph commands' `--wait SECONDS` (the discovery window), one wording and one range.
void add_discovery_wait_option(CLI::App& command, double& wait_s);
//! A graph name as given on the command line, made absolute: a relative name is taken from the
//! root, as ros2 topic info and node info do from their own nodes.
std::string absolute_graph_name(const std::string& name);
//! What the graph commands say when `kind` `name` ("topic", "/x") was not seen: one error line
//! on stderr; returns exit code 1 (ran, but failed).
int not_seen(const std::string& kind, const std::string& name, const Discovered& found,
             double wait_s);

//! `duo topic hz|bw TOPIC` (cmd_topic_rate.cpp): reports once a second until SIGINT, or `count`
//! reports when count > 0; exit 1 when the topic is not seen within the discovery wait.
struct TopicRateArgs {
  std::string topic;
  bool bandwidth{false};  // bw, else hz
  std::size_t window{0};  // periods (hz) or messages (bw)
  int count{0};
  double wait{2.0};
};
int topic_rate(const TopicRateArgs& args, const app::CommonOptions& common);

//! What hz, bw and delay print each second: `text` (nothing when empty); `counts` whether it
//! is one of the `--count K` reports (delay's "no new messages" is not).
struct SecondReport {
  std::string text;
  bool counts{true};
};
//! Once a second until SIGINT or SIGTERM, or until `count` > 0 counted reports: prints what
//! `report` returns. Installs the signal handlers.
void report_each_second(int count, const std::function<SecondReport()>& report);

//! `duo topic echo` and `duo topic delay` (cmd_topic_echo.cpp, cmd_topic_delay.cpp), subcommands
//! of `duo topic`.
Command add_topic_echo_command(CLI::App& topic, const app::CommonOptions& common);
Command add_topic_delay_command(CLI::App& topic, const app::CommonOptions& common);
//! The writers discovered on a topic: the type they declare (a reader's while there is no
//! writer) and how many of them are reliable and transient local.
struct TopicWriters {
  std::string type;  // DDS type name
  std::size_t writers{0};
  std::size_t reliable{0};
  std::size_t transient_local{0};
  //! ros2 topic echo's QoS for them: reliable when all are, transient local when all are.
  services::QosProfile qos() const;
};
//! nullopt when no endpoint of `topic` (a ROS name) was seen.
std::optional<TopicWriters> topic_writers(const services::GraphSnapshot& graph,
                                          const std::string& topic);
//! `duo topic pub TOPIC TYPE [YAML]` (cmd_topic_pub.cpp): `times` messages (0: until SIGINT)
//! at `rate` Hz; exit 2 on an unknown type or YAML the type refuses.
struct TopicPubArgs {
  std::string topic;
  std::string type;
  std::string yaml{"{}"};
  double rate{1.0};
  int times{0};
  bool once{false};
  std::string qos{"reliable"};
  double wait{5.0};  // seconds to wait for a subscriber before a bounded run
  bool list_types{false};
};
//! Adds `pub` and its options to `duo topic`, filling `args` (which must outlive the parse).
CLI::App* add_topic_pub(CLI::App& topic, TopicPubArgs& args);
int topic_pub(const TopicPubArgs& args, const app::CommonOptions& common);

//! This machine's name, for the default reasons of a stop ("an unnamed host" if it has none).
std::string host_name();

//! `duo stop [--robot R] [--why TEXT] [--release]` as a function, for `duo mission abort`:
//! engages (or releases) the latched stop of `robot` ("" every robot) and waits up to 1 s for
//! the bridges to confirm; exit 0 confirmed, 1 not.
int run_stop(const std::string& robot, const std::string& why, bool release,
             const app::CommonOptions& common);

//! `duo plan SCENARIO --remote` as a function, for `duo service call /duo/plan SCENARIO`.
int run_remote_plan(const std::string& scenario, const std::string& out, const std::string& plot,
                    double timeout_s, std::optional<int> domain);

}  // namespace duo::cli
