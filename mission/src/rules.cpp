#include "duo/mission/rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "duo/common/log.hpp"

namespace duo::mission {

using controller::AgentState;
using hardware_bridge::BridgeState;

std::optional<std::string> BridgeWatch::update(const RobotView& view, double now) {
  if (!view.bridge_state) return std::nullopt;  // nothing yet, or a state we do not know
  const BridgeState state = *view.bridge_state;
  if (state == BridgeState::kStopped) {
    return fmt::format("bridge-{} is stopped: {}", robot_, view.bridge_reason);
  }
  if (state == BridgeState::kRunning) {
    if (out_since_) {
      ++recovered_;
      log::get("mission")->warn(
          "bridge-{} back after {:.0f} ms out ({}: {}), within its {:.0f} ms grace", robot_,
          (now - *out_since_) * 1000, out_state_, out_reason_, grace_ * 1000);
      out_since_.reset();
    }
    ran_ = true;
    return std::nullopt;
  }
  // Before its first `running` the bridge is coming up (a failed first try is a `fault` or
  // `disconnected` it retries out of): the stack's start deadline covers that.
  if (!ran_) return std::nullopt;
  if (!out_since_) {
    out_since_ = now;
    out_state_ = view.bridge_state_text;
    out_reason_ = view.bridge_reason;
  }
  if (now - *out_since_ > grace_) {
    return fmt::format("bridge-{} out of running for {:.0f} ms, over its {:.0f} ms grace ({}: {})",
                       robot_, (now - *out_since_) * 1000, grace_ * 1000, out_state_, out_reason_);
  }
  return std::nullopt;
}

bool has_accepted(const RobotView& view, unsigned plan_id) {
  const auto s = view.controller_state;
  return view.plan_id == plan_id && (s == AgentState::kWaiting || s == AgentState::kTracking ||
                                     s == AgentState::kHolding || s == AgentState::kDone);
}

bool wheels_at_zero(const RobotView& view) {
  return view.bridge_state == BridgeState::kStopped && view.bridge_stop_engaged &&
         view.servos.size() == 2 &&
         std::all_of(view.servos.begin(), view.servos.end(),
                     [](const ServoView& s) { return s.current_a == 0.0; });
}

std::string agent_said(const RobotView& r) {
  return fmt::format("it reports plan {}, {}{}", r.plan_id,
                     r.controller_state_text.empty() ? "?" : r.controller_state_text,
                     r.controller_reason.empty() ? "" : ": " + r.controller_reason);
}

double age(double heard, double now) {
  return heard > 0 ? now - heard : std::numeric_limits<double>::infinity();
}

unsigned next_plan_id(double now_wall, unsigned highest_heard) {
  const double seconds = std::floor(std::max(0.0, now_wall));
  const unsigned from_clock =
      seconds >= 4294967295.0 ? 4294967295u : static_cast<unsigned>(seconds);
  return std::max(from_clock, highest_heard + 1);
}

}  // namespace duo::mission
