#pragma once
// report.json of cli.md ("duo demo"): what the mission achieved, field for field.

#include <filesystem>
#include <string>
#include <vector>

#include "duo/core/plan.hpp"

namespace duo::cli::demo {

struct ProcessRecord {
  std::string name;  // "sim", "bridge-left", ...
  int exit{-1};      // exit code, 128 + signal when killed
  double max_rss_mb{0};
};

struct RobotTracking {
  double rms_m{0};
  double max_m{0};
};

struct DemoReport {
  std::string scenario;
  std::string controller;
  bool success{false};
  double net_length{0};
  double duration_s{0};
  int objects_total{0};
  int objects_delivered{0};
  int robot_robot{0};
  int robot_obstacle{0};
  RobotTracking left, right;
  core::PlanStatus plan_status{core::PlanStatus::kError};
  int plan_N{0};
  double plan_cost_total{0};
  double planning_s{0};
  std::vector<ProcessRecord> processes;
  // Extensions (cli.md's fields come first and keep their meaning): why it failed, if it did.
  std::vector<std::string> failures;
};

//! The JSON text of cli.md's report.json.
std::string report_to_json(const DemoReport& report);
//! Writes it to `file`. Throws std::runtime_error when it cannot.
void save_report(const DemoReport& report, const std::filesystem::path& file);

}  // namespace duo::cli::demo
