// duo record TOPIC... --out FILE.mcap: records topics of the domain to an MCAP file until
// Ctrl-C or SIGTERM (docs/middleware.md, "Recording"), then says what it recorded.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"
#include "record/topic_recorder.hpp"

namespace duo::cli {
namespace {

struct RecordArgs {
  std::vector<std::string> topics;
  std::string out;
};

int record(const RecordArgs& args, const app::CommonOptions& common) {
  services::Node node("duo_record", "/", app::resolve_domain(common.domain));
  app::install_signal_handlers();
  TopicRecorder recorder(node, args.out, args.topics);
  std::cout << fmt::format("recording {} topic(s) to {}; Ctrl-C stops\n", args.topics.size(),
                           args.out)
            << std::flush;
  // A live line, at most once a second and only when the count moved.
  std::uint64_t shown = 0;
  while (!app::wait_for_shutdown(std::chrono::seconds(1))) {
    const std::uint64_t now = recorder.messages();
    if (now == shown) continue;
    shown = now;
    std::cout << fmt::format("recording: {} message(s) on {} topic(s)\n", now,
                             recorder.recorded().size())
              << std::flush;
  }
  try {
    recorder.close();
  } catch (const std::runtime_error& e) {
    std::cerr << app::error_line(e.what()) << "\n";
    return app::kExitFailed;
  }
  for (const auto& t : recorder.missing()) {
    log::get("record")->warn("{}: no writer of it appeared, so its type is unknown: not recorded",
                             t);
  }
  const auto topics = recorder.recorded();
  for (const auto& t : topics) {
    std::cout << fmt::format("  {}  [{}]  {} message(s)\n", t.topic, t.type, t.messages);
  }
  std::cout << fmt::format("recorded {} message(s) on {} topic(s) to {}\n", recorder.messages(),
                           topics.size(), args.out);
  return app::kExitOk;
}

}  // namespace

Command add_record_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* app = duo.add_subcommand(
      "record",
      "Record topics to an MCAP file (CDR messages with their ROS 2 schemas) until "
      "Ctrl-C");
  app->add_option("TOPIC", args->topics, "The topics to record (ROS names)")
      ->required()
      ->check(app::not_empty());
  app->add_option("--out", args->out, "The MCAP file to write")
      ->required()
      ->check(app::output_file());
  return {app, [args, &common] { return record(*args, common); }};
}

}  // namespace duo::cli
