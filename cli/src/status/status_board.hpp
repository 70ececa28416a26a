#pragma once
// `duo status`'s screen, DDS-free: the latest sample of each source (each robot's bridge,
// controller and localiser, the planner, the mission, the clocks) with the time it arrived, and
// from them the lines an operator reads, each source marked STALE when nothing came within its
// limit and MISSING when nothing ever came. Times are one steady clock [s] (0: never heard), so
// a test drives it with made-up times. The DDS side is cli/src/cmd_status.cpp.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "duo/mission/phase.hpp"
#include "duo/mission/preflight.hpp"
#include "duo/mission/robot_view.hpp"

namespace duo::cli::status {

//! How long a source may be silent before it is STALE [s]: 3 periods of its rate in topics.md
//! (bridge_status and controller_status 10 Hz; localizer_status and /duo/mission 2 Hz;
//! /duo/planner/status 1 Hz).
struct StaleLimits {
  double bridge{0.3};
  double controller{0.3};
  double localizer{1.5};
  double mission{1.5};
  double planner{3.0};
};

//! The last /duo/plan/progress the planning service published.
struct PlanProgressView {
  std::string request_id;
  std::string stage;  // queued | centerline | baseline | optimize | net_search | done
  unsigned iteration{0};
  double cost{0};
  double elapsed{0};  // [s] since the service took the request
};

//! The last /duo/planner/status: the service's load and what ended last.
struct PlannerLoadView {
  unsigned workers{0};
  unsigned running{0};
  unsigned queued{0};
  unsigned queue_limit{0};
  std::uint64_t accepted{0};
  std::uint64_t refused{0};
  std::uint64_t finished{0};
  std::string last_request_id;  // "" before any request ended
  std::string last_outcome;
  double last_seconds{0};
};

struct PlannerView {
  std::vector<std::string> servers;  // the nodes discovery shows serving /duo/plan
  std::optional<PlannerLoadView> load;
  double load_heard{0};
  std::optional<PlanProgressView> progress;
  double progress_heard{0};
};

struct StatusInput {
  std::vector<std::pair<std::string, duo::mission::RobotView>> robots;  // in the order shown
  std::optional<duo::mission::MissionProgress> mission;
  double mission_heard{0};
  PlannerView planner;
  //! Each agent's clock against ours ("bridge-left", "controller-right"); none: not measured
  //! (yet), and the clock lines are left out.
  std::optional<std::vector<duo::mission::ClockReading>> clocks;
  double clock_tolerance{0.020};  // [s] the preflight's limit (MissionRules::clock_tolerance)
  double now{0};                  // the steady clock [s] every age is taken at
};

enum class Freshness { kFresh, kStale, kMissing };
//! kMissing when never heard (`heard` 0), kStale when heard more than `limit` before `now`.
Freshness freshness(double heard, double now, double limit);

struct Screen {
  std::vector<std::string> lines;
  //! What makes `duo status` exit 1: a bridge or controller missing or stale, a bridge
  //! disconnected or in fault. One short phrase each ("bridge right MISSING").
  std::vector<std::string> problems;
};

//! The whole screen: bridges, controllers, localisers, planner, mission, clocks, then one
//! summary line (ok, or the problems).
Screen render(const StatusInput& in, const StaleLimits& limits = StaleLimits());

}  // namespace duo::cli::status
