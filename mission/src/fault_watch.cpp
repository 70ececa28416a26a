#include "duo/mission/fault_watch.hpp"

#include <fmt/format.h>

namespace duo::mission {
FaultWatch::FaultWatch(const MissionRules& rules)
    : rules_(rules),
      bridges_{BridgeWatch("left", rules.bridge_grace), BridgeWatch("right", rules.bridge_grace)} {}

std::optional<std::string> FaultWatch::check(const MonitorSnapshot& s, unsigned plan_id,
                                             bool plan_accepted) {
  for (const bool left : {true, false}) {
    const RobotView& r = s.robot(left);
    const char* robot = robot_name(left);
    if (auto fault = bridges_[left ? 0 : 1].update(r, s.taken)) return fault;
    if (const double a = age(r.bridge_heard, s.taken); a > rules_.stale_after) {
      return fmt::format("bridge-{} silent: no bridge_status for {:.2f} s", robot, a);
    }
    if (const double a = age(r.controller_heard, s.taken); a > rules_.stale_after) {
      return fmt::format("controller-{} silent: no controller_status for {:.2f} s", robot, a);
    }
    if (r.controller_state == controller::AgentState::kStopped) {
      return fmt::format("controller-{} stopped: {}", robot, r.controller_reason);
    }
    if (plan_accepted && r.plan_id != plan_id) {
      return fmt::format("controller-{} is no longer on plan {} ({})", robot, plan_id,
                         agent_said(r));
    }
    if (const double a = age(r.pose_heard, s.taken); a > rules_.stale_after) {
      return fmt::format("pose-{} stale: no /duo/{}/pose for {:.2f} s", robot, robot, a);
    }
  }
  return std::nullopt;
}

int FaultWatch::recovered_dropouts() const {
  return bridges_[0].recovered() + bridges_[1].recovered();
}

}  // namespace duo::mission
