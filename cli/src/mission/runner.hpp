#pragma once
// A mission on a running duo (docs/operations.md): preflight, start, follow, report. The one
// implementation behind `duo mission run` and `duo demo` (which first starts the simulated
// stack): both call MissionRunner::run on the same monitor types.

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "duo/mission/fault_watch.hpp"
#include "duo/mission/phase.hpp"
#include "duo/mission/preflight.hpp"
#include "duo/mission/report.hpp"
#include "duo/mission/rules.hpp"
#include "monitor.hpp"

namespace duo::cli::mission {

using duo::mission::MissionPhase;
using duo::mission::MissionReport;
using duo::mission::MissionRules;

struct MissionOptions {
  MissionRules rules;         // rules.start_delay is --start-in
  std::filesystem::path out;  // report.json, mission.mcap, the plots; empty: none
  bool record{true};          // mission.mcap of every topic heard
  std::chrono::milliseconds clock_timeout{2000};  // per agent, for the clock estimate
};

enum class MissionEnd { kRefused, kSucceeded, kFailed };

struct MissionResult {
  MissionEnd end{MissionEnd::kFailed};
  std::vector<duo::mission::CheckLine> preflight;
  MissionReport report;
  double start_time{0};  // the plan's wall-clock start [s since the epoch]; 0: never sent
  core::Plan sent;       // the plan as sent: its points at the times they are driven (pacing)
  bool interrupted{false};
};

//! /duo/mission at 2 Hz (topics.md) from the first announce() until destruction.
class MissionHeartbeat {
 public:
  explicit MissionHeartbeat(MissionMonitor& monitor) : monitor_(monitor) {}
  ~MissionHeartbeat();
  MissionHeartbeat(const MissionHeartbeat&) = delete;
  MissionHeartbeat& operator=(const MissionHeartbeat&) = delete;

  //! Sets the state; the first call starts the 2 Hz publication.
  void announce(MissionPhase state, const std::string& message);
  //! The progress fields, kept with the current state.
  void progress(const duo::mission::MissionProgress& p);
  //! Sets the final state and publishes it at once.
  void finish(MissionPhase state, const std::string& message);
  void set_scenario(const std::string& name);

 private:
  void loop();
  MissionMonitor& monitor_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_{false};
  duo::mission::MissionProgress state_;
  std::thread thread_;
};

class MissionRunner {
 public:
  MissionRunner(MissionMonitor& monitor, MissionHeartbeat& heartbeat, MissionOptions options);

  //! Runs `plan` on the duo. `scenario`: what the plan is checked against in the preflight
  //! (none: the preflight fails, naming why in `scenario_problem`).
  MissionResult run(const core::Plan& plan, const std::optional<core::Scenario>& scenario,
                    const std::string& scenario_problem = "");

  //! After /duo/stop: waits (stop_timeout) until every bridge still reporting has written
  //! zero torque; returns why not, naming the bridge, or "".
  std::string wait_wheels_stopped();

 private:
  std::vector<duo::mission::CheckLine> preflight(const core::Plan& plan,
                                                 const std::optional<core::Scenario>& scenario,
                                                 const std::string& scenario_problem);
  //! Publishes the plan until both agents acknowledge it; returns why not, or "".
  std::string start(const core::Plan& plan, unsigned plan_id, double start_time,
                    duo::mission::FaultWatch& faults);
  //! Follows it to its end plus the settling time; returns why it ended early, or "".
  std::string follow(const core::Plan& plan, unsigned plan_id, double start_time,
                     duo::mission::FaultWatch& faults, MissionResult& result);
  //! report.json's numbers and the plots; `completed`: the plan ran to its end, so the goals
  //! and the objects are judged (after a fault its reason says enough).
  void report(const core::Plan& plan, const std::optional<core::Scenario>& scenario,
              MissionResult& result, double end_time, bool completed);
  void print_progress(const MonitorSnapshot& s, double elapsed, double duration);

  MissionMonitor& monitor_;
  MissionHeartbeat& heartbeat_;
  MissionOptions options_;
  double follow_since_{0};  // steady clock: stops heard after it end the mission
};

}  // namespace duo::cli::mission
