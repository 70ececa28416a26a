#include "duo/services/node.hpp"

#include <cmath>
#include <mutex>
#include <stdexcept>

#include "dds/node_core.hpp"
#include "dds/raw_type_support.hpp"
#include "duo/common/log.hpp"
#include "duo/services/time.hpp"

namespace duo::services {
namespace {

bool valid_token(const std::string& t) {
  if (t.empty() || std::isdigit(static_cast<unsigned char>(t[0]))) return false;
  for (char c : t) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

void check_name(const std::string& full) {
  // A ROS name: "/" separated tokens of [A-Za-z0-9_], none starting with a digit.
  if (full.empty() || full[0] != '/')
    throw std::invalid_argument("invalid ROS name '" + full + "'");
  std::size_t start = 1;
  while (start <= full.size()) {
    const auto end = full.find('/', start);
    const std::string token = full.substr(start, end == std::string::npos ? end : end - start);
    if (!valid_token(token)) throw std::invalid_argument("invalid ROS name '" + full + "'");
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

// A bad DUO_TEST_CLOCK_SHIFT_MS fails the program when it creates its first node (exit 2, the
// variable named), never later in a stamp; a good one is announced loudly, once.
void check_clock_shift() {
  const auto shift = clock_shift();
  if (shift.count() == 0) return;
  static std::once_flag once;
  std::call_once(once, [shift] {
    const double ms = static_cast<double>(shift.count()) / 1e6;
    log::get("services")
        ->warn(
            "{}={}: THIS PROCESS'S WALL CLOCK IS SHIFTED {} ms {} the machine's, in every "
            "stamp and plan time (a test-only option: never set it on a robot)",
            kClockShiftVariable, ms, std::fabs(ms), ms > 0 ? "ahead of" : "behind");
  });
}

}  // namespace

Node::Node(const NodeOptions& options) {
  check_clock_shift();
  if (!valid_token(options.name)) {
    throw std::invalid_argument("invalid node name '" + options.name + "'");
  }
  if (options.ns != "/") check_name(options.ns);
  core_ = std::make_shared<NodeCore>(options);
}

Node::Node(const std::string& name, const std::string& ns, int domain_id)
    : Node(NodeOptions{name, ns, domain_id}) {}

Node::~Node() = default;

const std::string& Node::name() const { return core_->options().name; }
const std::string& Node::ns() const { return core_->options().ns; }
std::string Node::fully_qualified_name() const { return core_->fully_qualified_name(); }
int Node::domain_id() const { return core_->options().domain_id; }

std::string Node::resolve(const std::string& name) const {
  std::string full;
  if (name.rfind("~/", 0) == 0) {
    full = fully_qualified_name() + name.substr(1);
  } else if (!name.empty() && name[0] == '/') {
    full = name;
  } else {
    full = (ns() == "/" ? "" : ns()) + "/" + name;
  }
  check_name(full);
  return full;
}

GraphSnapshot Node::graph() const { return core_->graph(); }

QosProfile Node::service_qos() {
  QosProfile q = QosProfile::reliable();
  q.history = QosProfile::History::kKeepAll;
  return q;
}

std::shared_ptr<WriterEndpoint> Node::make_writer(const std::string& dds_topic,
                                                  const TypeSupportHandle& type,
                                                  const QosProfile& qos) {
  return std::make_shared<WriterEndpoint>(core_, dds_topic, type, qos);
}

std::shared_ptr<ReaderEndpoint> Node::make_reader(const std::string& dds_topic,
                                                  const TypeSupportHandle& type,
                                                  const QosProfile& qos,
                                                  ReaderEndpoint::SampleHandler handler) {
  return std::make_shared<ReaderEndpoint>(core_, dds_topic, type, qos, std::move(handler));
}

std::shared_ptr<NodeCore> Node::raw_core() {
  std::lock_guard lock(raw_mutex_);
  if (!raw_core_) {
    NodeOptions options = core_->options();
    options.name += "_raw";
    raw_core_ = std::make_shared<NodeCore>(options, /*raw_types=*/true);
  }
  return raw_core_;
}

std::shared_ptr<RawSubscription> Node::create_raw_subscription(const std::string& topic,
                                                               const std::string& dds_type,
                                                               const QosProfile& qos,
                                                               RawSubscription::Callback callback) {
  const std::string ros = resolve(topic);
  auto sub =
      std::shared_ptr<RawSubscription>(new RawSubscription(ros, dds_type, std::move(callback)));
  sub->attach(std::make_shared<ReaderEndpoint>(
      raw_core(), topic_to_dds(ros), raw_type_support(dds_type), qos, sub->sample_handler()));
  return sub;
}

std::shared_ptr<RawPublisher> Node::create_raw_publisher(const std::string& topic,
                                                         const std::string& dds_type,
                                                         const QosProfile& qos) {
  const std::string ros = resolve(topic);
  return std::shared_ptr<RawPublisher>(
      new RawPublisher(ros, dds_type,
                       std::make_shared<WriterEndpoint>(raw_core(), topic_to_dds(ros),
                                                        raw_type_support(dds_type), qos)));
}

bool RawPublisher::write(std::span<const std::uint8_t> cdr) {
  const RawSample sample{std::vector<std::uint8_t>(cdr.begin(), cdr.end())};
  return endpoint_->write(&sample);
}

const char* to_string(CallError e) {
  switch (e) {
    case CallError::kNone:
      return "none";
    case CallError::kNoServer:
      return "no server";
    case CallError::kTimedOut:
      return "timed out";
    case CallError::kServerGone:
      return "server gone";
    case CallError::kSendFailed:
      return "send failed";
  }
  return "unknown";
}

}  // namespace duo::services
