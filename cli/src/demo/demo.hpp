#pragma once
// `duo demo`, the main job of cli.md: plan a scenario on the planning service, run the plan on
// the simulator through the real bridges and controller agents, and write report.json, the
// plots and every process's log.

#include <optional>
#include <string>
#include <vector>

#include "duo/mission/rules.hpp"

namespace duo::cli::demo {

struct DemoOptions {
  std::string scenario{"scenarios/lab-8.yaml"};
  std::string controller{"mrac"};  // mrac | model
  bool compare{false};             // run the plan with mrac, then with model
  int runs{1};                     // runs of each controller, 1 to kMaxRuns
  std::string pose{"lidar"};       // lidar: a duo-localizer per robot; truth: the simulator's
  std::string out{"demo-out"};
  std::string speed{"1"};            // only real time: see docs/demo.md
  std::optional<int> domain;         // the common --domain; else a free one
  double planning_timeout_s{180};    // waiting for the service and its plan
  duo::mission::MissionRules rules;  // the preflight, the plan's handshake, faults, the stop

  static constexpr int kMaxRuns = 20;

  //! Throws std::invalid_argument naming the bad option.
  void validate() const;
  //! The controllers each run uses, in order: mrac and model with `compare`, else `controller`.
  std::vector<std::string> controllers() const;
  //! More than one run: each in its own directory under `out`, and a summary.
  bool several_runs() const { return compare || runs > 1; }
};

//! Runs the demo; returns the exit code of cli.md (0 success, 1 mission failed or
//! interrupted, 2 bad input).
int run_demo(const DemoOptions& options);

}  // namespace duo::cli::demo
