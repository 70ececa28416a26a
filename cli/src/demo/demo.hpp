#pragma once
// `duo demo`, the main job of cli.md: plan a scenario on the planning service, run the plan on
// the simulator through the real bridges and controller agents, and write report.json, the
// plots and every process's log.

#include <optional>
#include <string>

#include "duo/mission/rules.hpp"

namespace duo::cli::demo {

struct DemoOptions {
  std::string scenario{"scenarios/lab-8.yaml"};
  std::string controller{"mrac"};  // mrac | model
  std::string pose{"lidar"};       // lidar: a duo-localizer per robot; truth: the simulator's
  std::string out{"demo-out"};
  std::string speed{"1"};            // only real time: see docs/demo.md
  std::optional<int> domain;         // the common --domain; else a free one
  double planning_timeout_s{180};    // waiting for the service and its plan
  duo::mission::MissionRules rules;  // the preflight, the plan's handshake, faults, the stop

  //! Throws std::invalid_argument naming the bad option.
  void validate() const;
};

//! Runs the demo; returns the exit code of cli.md (0 success, 1 mission failed or
//! interrupted, 2 bad input).
int run_demo(const DemoOptions& options);

}  // namespace duo::cli::demo
