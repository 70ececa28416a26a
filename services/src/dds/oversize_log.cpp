#include "oversize_log.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <map>
#include <mutex>
#include <regex>
#include <set>

#include "duo/common/log.hpp"

namespace duo::services {
namespace {

namespace dds = eprosima::fastdds::dds;

struct Registry {
  std::mutex mutex;
  std::multimap<std::uint32_t, std::string> topics;  // payload size -> topic of a reader
  std::once_flag consumer_installed;
};

// Never destroyed: Fast DDS's log thread may call the consumer while statics are torn down.
Registry& registry() {
  static auto* r = new Registry;
  return *r;
}

//! Passes Fast DDS's oversize refusals on to our log; everything else is left to the consumers
//! Fast DDS already has (its stdout consumer prints its own line for the same refusal).
class OversizeConsumer : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    const std::string line = OversizeLog::describe(entry.message);
    if (!line.empty()) log::get("dds")->warn("{}", line);
  }
};

}  // namespace

void OversizeLog::add(std::uint32_t payload_max, const std::string& topic) {
  Registry& r = registry();
  std::call_once(r.consumer_installed,
                 [] { dds::Log::RegisterConsumer(std::make_unique<OversizeConsumer>()); });
  std::lock_guard lock(r.mutex);
  r.topics.emplace(payload_max, topic);
}

void OversizeLog::remove(std::uint32_t payload_max, const std::string& topic) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto [first, last] = r.topics.equal_range(payload_max);
  for (auto it = first; it != last; ++it) {
    if (it->second == topic) {
      r.topics.erase(it);
      return;
    }
  }
}

std::string OversizeLog::describe(const std::string& message) {
  // ReaderHistory::can_change_be_added_nts (Fast DDS 2.9.1,
  // src/cpp/rtps/history/ReaderHistory.cpp).
  static const auto* refusal = new std::regex(  // never destroyed, as the registry
      "Change payload size of '([0-9]+)' bytes is larger than the history payload size of "
      "'([0-9]+)' bytes");
  std::smatch m;
  if (!std::regex_search(message, m, *refusal)) return "";
  const auto size = static_cast<std::uint32_t>(std::stoul(m[2].str()));
  Registry& r = registry();
  std::set<std::string> names;  // a topic once, however many of our readers it has
  {
    std::lock_guard lock(r.mutex);
    const auto [first, last] = r.topics.equal_range(size);
    for (auto it = first; it != last; ++it) names.insert(it->second);
  }
  if (names.empty()) return "";
  std::string topics;
  for (const auto& n : names) topics += (topics.empty() ? "" : ", ") + n;
  return "dropped a sample of " + m[1].str() + " bytes on " + topics +
         ": over the type's bound of " + m[2].str() +
         " bytes (a writer built with an unbounded copy of the type?)";
}

}  // namespace duo::services
