#include "duo/common/stop_latch.hpp"

#include <utility>

namespace duo::common {

namespace {
constexpr const char* kRelayPrefix = "relay of ";
}

StopOrigin origin(const StopCommand& command) {
  const std::string prefix = kRelayPrefix;
  if (command.why.rfind(prefix, 0) != 0) return {command.who, command.why};
  const std::string rest = command.why.substr(prefix.size());
  const auto colon = rest.find(": ");
  if (colon == std::string::npos) return {rest, ""};
  return {rest.substr(0, colon), rest.substr(colon + 2)};
}

StopCommand relay_of(const StopCommand& deciding, const std::string& relayer,
                     const std::string& robot) {
  const StopOrigin from = origin(deciding);
  StopCommand relay = deciding;
  relay.who = relayer;
  relay.why = kRelayPrefix + from.who + ": " + from.why;
  relay.robot = robot;
  return relay;
}

StopLatch::StopLatch(std::string robot, std::string self)
    : robot_(std::move(robot)), self_(std::move(self)) {}

bool StopLatch::apply(const StopCommand& command) {
  if (!command.robot.empty() && command.robot != robot_) return false;
  if (command.who == self_) return false;  // our own relay, heard back
  if (deciding_ && command.stamp_ns <= deciding_->stamp_ns) return false;
  const bool changed = command.engage != engaged_;
  engaged_ = command.engage;
  deciding_ = command;
  return changed;
}

std::string StopLatch::reason() const {
  if (!engaged_ || !deciding_) return "";
  const StopOrigin from = origin(*deciding_);
  return "stop from " + from.who + (from.why.empty() ? "" : ": " + from.why);
}

std::optional<StopCommand> StopLatch::relay() const {
  if (!deciding_) return std::nullopt;
  return relay_of(*deciding_, self_, robot_);
}

}  // namespace duo::common
