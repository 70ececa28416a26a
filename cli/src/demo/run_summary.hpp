#pragma once
// Several runs of one plan (`duo demo --compare`, `duo demo --runs K`): each run's report.json
// gathered into one table per controller, as the paper compares MRAC with the model-based law
// (Fig. 5) and repeats a mission (Fig. 8). No DDS here: the runs' reports in, text out.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "duo/mission/report.hpp"

namespace duo::cli::demo {

//! One run's outcome: which controller, which of its runs (1-based), its report.
struct RunRecord {
  std::string controller;
  int run{1};
  std::string dir;  // the run's directory, relative to the demo's --out
  duo::mission::MissionReport report;
};

//! The runs of one controller, summarised.
struct ControllerSummary {
  std::string controller;
  int runs{0};
  int succeeded{0};
  int objects_total{0};
  int delivered_min{0}, delivered_max{0};
  int robot_robot{0}, robot_obstacle{0};  // summed over the runs that the simulator counted
  double tracking_rms_m{0};               // mean over the runs of the worse robot's RMS
  double tracking_max_m{0};               // the largest error of any robot in any run
  //! The plan time each failed run ended at [s], in run order (empty: none failed).
  std::vector<double> time_to_failure_s;
};

//! Where several runs of one robot were, point for point: the mean position of each point
//! and the largest distance of any run from it (Fig. 8's ribbon).
struct RunSpread {
  std::vector<core::Vec2> mean;
  std::vector<double> radius;  // [m]
};

//! The spread of `runs`, each the same robot's driven trajectory at the same plan's points
//! (as many points each; the shortest sets how many are taken). Empty for no runs.
RunSpread run_spread(const std::vector<core::Trajectory>& runs);

//! One summary per controller, in the order each first appears in `runs`.
std::vector<ControllerSummary> summarise(const std::vector<RunRecord>& runs);

//! The table printed at the end: one row per controller (runs, succeeded, delivered,
//! collisions, tracking RMS and max, time to failure).
std::string summary_table(const std::vector<ControllerSummary>& summaries);

//! summary.json: the scenario and plan, every run (its directory, success, its executed cost,
//! the first failure) and the summaries.
std::string summary_to_json(const std::vector<RunRecord>& runs,
                            const std::vector<ControllerSummary>& summaries);

//! Writes summary_to_json to `file`. Throws std::runtime_error when it cannot.
void save_summary(const std::vector<RunRecord>& runs,
                  const std::vector<ControllerSummary>& summaries,
                  const std::filesystem::path& file);

}  // namespace duo::cli::demo
