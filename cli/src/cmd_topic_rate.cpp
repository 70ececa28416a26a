// duo topic hz|bw TOPIC: a raw (type-agnostic) subscription to TOPIC, its type taken from
// discovery as `duo topic info` does, and once a second the rate or bandwidth ros2 topic hz|bw
// would print. The statistics are graph/topic_stats.*.

#include <chrono>
#include <iostream>
#include <mutex>
#include <string>

#include "command.hpp"
#include "duo/services/node.hpp"
#include "graph/topic_stats.hpp"

namespace duo::cli {

int topic_rate(const TopicRateArgs& args, const app::CommonOptions& common) {
  const std::string topic = absolute_graph_name(args.topic);
  const auto found = discover_graph(args.wait, common);
  const std::string dds_topic = services::topic_to_dds(topic);
  std::string type;
  for (const auto& e : found.graph.endpoints) {
    if (e.topic != dds_topic) continue;
    // A writer's type is what arrives; a reader's is the best guess while no writer is seen.
    if (type.empty() || e.writer) type = e.type;
    if (e.writer) break;
  }
  if (type.empty()) return not_seen("topic", topic, found, args.wait);

  using Clock = std::chrono::steady_clock;
  std::mutex mutex;
  graph::RateWindow rate(args.window);
  graph::BandwidthWindow bandwidth(args.window);
  services::Node node("_duo_topic", "/duo", found.domain);
  // Best effort: it matches a reliable writer and a best-effort one alike.
  auto sub = node.create_raw_subscription(topic, type, services::QosProfile::sensor(),
                                          [&](const services::RawMessage& m) {
                                            const auto at = Clock::now().time_since_epoch();
                                            std::lock_guard lock(mutex);
                                            if (args.bandwidth) {
                                              bandwidth.add(at, m.cdr.size());
                                            } else {
                                              rate.add(at);
                                            }
                                          });

  std::uint64_t reported_arrivals = 0;
  report_each_second(args.count, [&]() -> SecondReport {
    std::lock_guard lock(mutex);
    // As ros2: nothing until there is data, and nothing again while none new arrives.
    const std::uint64_t arrivals = args.bandwidth ? bandwidth.arrivals() : rate.arrivals();
    if (arrivals == reported_arrivals) return {};
    std::string out;
    if (args.bandwidth) {
      if (auto s = bandwidth.stats(Clock::now().time_since_epoch())) {
        out = graph::format_bandwidth(*s);
      }
    } else if (auto s = rate.stats()) {
      out = graph::format_rate(*s);
    }
    if (!out.empty()) reported_arrivals = arrivals;
    return {out};
  });
  return app::kExitOk;
}

}  // namespace duo::cli
