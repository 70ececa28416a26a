#pragma once
// The mission's preflight (docs/operations.md, "Preflight"): one line per check, each `ok`,
// a warning, or what is wrong. Any failed check refuses the mission before anything is
// published. DDS-free: the adapter gathers the inputs, this judges them.

#include <optional>
#include <string>
#include <vector>

#include "duo/core/feasibility.hpp"
#include "duo/core/plan.hpp"
#include "duo/mission/robot_view.hpp"
#include "duo/mission/rules.hpp"

namespace duo::mission {

//! One agent's clock against this machine's, estimated over DDS (request/reply).
struct ClockReading {
  std::string agent;             // "controller-left", "bridge-right"
  std::optional<double> offset;  // [s] the agent's clock minus ours; none: no estimate
  double round_trip{0};          // [s] of the sample the estimate came from
  std::string error;             // why there is no estimate
};

struct PreflightInput {
  MonitorSnapshot snapshot;  // its `taken` is "now" for every age
  core::Plan plan;
  //! The plan's feasibility against its scenario; none when there was no scenario to check
  //! it against (then `scenario_problem` says why).
  std::optional<core::FeasibilityReport> feasibility;
  std::string scenario_name;
  std::string scenario_problem;
  std::vector<ClockReading> clocks;
};

enum class CheckLevel { kOk, kWarning, kFailed };

struct CheckLine {
  std::string name;  // "bridge-left", "pose-right", "plan", "clock controller-left", "net"
  CheckLevel level{CheckLevel::kOk};
  std::string detail;
};

//! Every check, in a fixed order: bridges, controllers, poses, the plan, clocks, the net.
std::vector<CheckLine> run_preflight(const PreflightInput& in, const MissionRules& rules);

//! No check failed (warnings pass).
bool preflight_passed(const std::vector<CheckLine>& lines);

//! "bridge-left          ok       running, status 0.04 s old".
std::string format_check(const CheckLine& line);

//! The smallest difference between two angles [rad], in [0, pi].
double angle_difference(double a, double b);

}  // namespace duo::mission
