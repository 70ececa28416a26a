#pragma once
// report.json of cli.md: what a mission achieved, field for field. `duo demo` and
// `duo mission run` write the same file; what only a simulator can tell (objects delivered,
// collisions) is null where no simulator told it.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/plan.hpp"

namespace duo::mission {

struct ProcessRecord {
  std::string name;  // "sim", "bridge-left", ...
  int exit{-1};      // exit code, 128 + signal when killed
  double max_rss_mb{0};
};

struct RobotTracking {
  double rms_m{0};
  double max_m{0};
};

//! The localiser's pose against the simulator's truth (`duo demo --pose lidar`).
struct LocalisationAccuracy {
  double rms_m{0};
  double max_m{0};
  double heading_rms_rad{0};
};

struct ObjectCount {
  int total{0};
  int delivered{0};
};

struct Collisions {
  int robot_robot{0};
  int robot_obstacle{0};
};

struct MissionReport {
  std::string scenario;
  std::string controller;
  bool success{false};
  double net_length{0};
  double duration_s{0};
  std::optional<ObjectCount> objects;    // null: no simulator told them
  std::optional<Collisions> collisions;  // null: no simulator told them
  RobotTracking left, right;
  core::PlanStatus plan_status{core::PlanStatus::kError};
  int plan_N{0};
  double plan_cost_total{0};
  double planning_s{0};
  std::vector<ProcessRecord> processes;  // the processes the command started (none for a mission)
  // Extensions (cli.md's fields come first and keep their meaning).
  unsigned plan_id{0};
  std::vector<std::string> failures;  // why it is not a success
  //! The plan's duration against the one its points were driven in (pacing.hpp); null when no
  //! plan was sent.
  struct Pacing {
    double planned_s{0}, paced_s{0};
    int slowed_steps{0};
  };
  std::optional<Pacing> pacing;
  //! Eq. 10's terms (plan.md's `cost`) of the plan, and of the paths the robots drove at the
  //! plan's points: the latter where a simulator knows the truth and every point was driven.
  std::optional<core::CostTerms> planned_cost, executed_cost;
  //! Per robot, where the poses came from a localiser and a simulator knows the truth.
  std::optional<std::pair<LocalisationAccuracy, LocalisationAccuracy>> localisation;
};

//! The objects cli.md counts delivered: centre within `net_length` of the midpoint of the two
//! goal positions.
int delivered_objects(const std::vector<core::Vec2>& objects, const core::Vec2& goal_left,
                      const core::Vec2& goal_right, double net_length);

//! The JSON text of cli.md's report.json.
std::string report_to_json(const MissionReport& report);
//! Writes it to `file`. Throws std::runtime_error when it cannot.
void save_report(const MissionReport& report, const std::filesystem::path& file);

}  // namespace duo::mission
