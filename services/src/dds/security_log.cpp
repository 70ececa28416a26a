#include "security_log.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <map>
#include <mutex>
#include <regex>

#include "duo/common/log.hpp"

namespace duo::services {
namespace {

namespace dds = eprosima::fastdds::dds;

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::string> names;  // GUID prefix -> claimed participant name
  std::once_flag installed;
};

// Never destroyed: Fast DDS's log thread may call the consumer while statics are torn down.
Registry& registry() {
  static auto* r = new Registry;
  return *r;
}

class RefusalConsumer : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    if (entry.context.category == nullptr) return;
    const std::string category = entry.context.category;
    if (category.rfind("SECURITY", 0) != 0) return;
    const std::string line = SecurityLog::describe(entry.message);
    if (!line.empty()) log::get("dds")->warn("{}", line);
  }
};

}  // namespace

void SecurityLog::install() {
  std::call_once(registry().installed,
                 [] { dds::Log::RegisterConsumer(std::make_unique<RefusalConsumer>()); });
}

void SecurityLog::remember(const std::string& guid_prefix, const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (name.empty()) {
    r.names.erase(guid_prefix);
  } else {
    r.names[guid_prefix] = name;
  }
}

namespace {

// Fast DDS ends each reason with the source line that threw it: " (./src/cpp/...cpp:1247)".
std::string reason_of(std::string text) {
  static const auto* where = new std::regex(R"( \([^()]*\.cpp:[0-9]+\))");
  text = std::regex_replace(text, *where, "");
  while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string participant(const std::string& prefix) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = r.names.find(prefix);
  return it == r.names.end() ? "participant " + prefix
                             : "participant " + prefix + " (\"" + it->second + "\")";
}

}  // namespace

std::string SecurityLog::describe(const std::string& message) {
  static const auto* endpoint = new std::regex(
      R"(Error checking create remote (writer|reader) ([0-9a-f.]+)\|([0-9a-f.]+) \((.*)\)\s*$)");
  static const auto* permissions = new std::regex(
      R"(Error validating remote permissions for ([0-9a-f.]+)\|\S* \((.*)\)\.?\s*$)");
  static const auto* domain =
      new std::regex(R"(Error checking remote participant\s+([0-9a-f.]+)\|\S* \((.*)\)\.?\s*$)");
  std::smatch m;
  if (std::regex_search(message, m, *endpoint)) {
    return "refused the " + m[1].str() + " " + m[2].str() + "|" + m[3].str() + " of " +
           participant(m[2].str()) + ": " + reason_of(m[4].str()) +
           " (its permissions do not allow it)";
  }
  if (std::regex_search(message, m, *permissions)) {
    return "refused " + participant(m[1].str()) +
           ": its permissions are not signed by this keystore's permissions CA (" +
           reason_of(m[2].str()) + ")";
  }
  if (std::regex_search(message, m, *domain)) {
    return "refused " + participant(m[1].str()) + ": " + reason_of(m[2].str());
  }
  return "";
}

}  // namespace duo::services
