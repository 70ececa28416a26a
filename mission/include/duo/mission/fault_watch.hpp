#pragma once
// What ends a running mission (docs/operations.md, "Follow"): a bridge in `fault` or
// `disconnected` past its grace or `stopped`, a controller `stopped` or off the plan, a status
// or pose not heard for `stale_after`. The client then publishes /duo/stop first and reports.

#include <array>
#include <optional>
#include <string>

#include "duo/mission/robot_view.hpp"
#include "duo/mission/rules.hpp"

namespace duo::mission {

class FaultWatch {
 public:
  explicit FaultWatch(const MissionRules& rules);

  //! Why the mission must end at the snapshot's time, if it must. `plan_accepted`: both agents
  //! have acknowledged plan `plan_id`, so one that reports another id has left it.
  std::optional<std::string> check(const MonitorSnapshot& s, unsigned plan_id, bool plan_accepted);

  //! Bridge dropouts that came back within their grace, both robots.
  int recovered_dropouts() const;

 private:
  MissionRules rules_;
  std::array<BridgeWatch, 2> bridges_;  // left, right
};

}  // namespace duo::mission
