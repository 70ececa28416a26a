#pragma once
// The mission itself: plan on the service, bring up the simulator, bridges and controllers,
// publish the plan, follow it to its end (or a fault, or an interrupt), and keep /duo/mission
// up to date at 2 Hz throughout.

#include <array>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "demo.hpp"
#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "mission_monitor.hpp"
#include "mission_rules.hpp"
#include "stack.hpp"

namespace duo::cli::demo {

struct MissionTiming {
  bool started{false};   // the plan was published to running controllers
  double start_time{0};  // the plan's wall-clock start [s since the epoch]
};

struct MissionOutcome {
  MissionTiming timing;
  double duration_s{0};               // from the plan's start to the mission's end
  std::vector<std::string> failures;  // faults, refusals, an interrupt
};

class Mission {
 public:
  Mission(MissionMonitor& monitor, Stack& stack, int domain, std::string scenario_name,
          const DemoOptions& options);
  ~Mission();  // stops the /duo/mission heartbeat
  Mission(const Mission&) = delete;
  Mission& operator=(const Mission&) = delete;

  //! Starts duo-planner and plans `scenario` on it; an error plan says why it could not.
  core::Plan plan(const core::Scenario& scenario);
  //! Steps 2-4 of the demo for an ok plan.
  MissionOutcome execute(const std::filesystem::path& scenario_file, const core::Plan& plan);
  //! Sets the final /duo/mission state and publishes it at once.
  void publish_final(MissionPhase state, const std::string& message);

 private:
  // The steps of execute(); each returns an empty string when done, else why it failed.
  std::string start_stack(const std::filesystem::path& scenario_file, const core::Plan& plan);
  std::string start_plan(const core::Plan& plan, MissionOutcome& outcome);
  std::string follow(const core::Plan& plan, MissionOutcome& outcome);
  //! After /duo/stop: waits (stop_timeout) until every bridge still running reports zero
  //! torque written; returns why not, naming the bridge, or an empty string.
  std::string stop_wheels();
  void report_progress(const MonitorSnapshot& s, double elapsed, double duration);
  void print_progress(const MonitorSnapshot& s, double elapsed, double duration);
  //! A process that ended, a bridge out for longer than its grace (or stopped), a controller
  //! stopped, an interrupt; and once the plan is accepted, a controller that left it.
  std::optional<std::string> first_fault(const MonitorSnapshot& s, bool plan_accepted);

  //! The demo runs one plan per run, always under this id.
  static constexpr unsigned kPlanId = 1;

  void set_state(MissionPhase state, const std::string& message);
  void heartbeat();
  //! Waits for `ready` with a deadline, failing early on a dead process or an interrupt;
  //! returns an empty string when ready, else why not.
  std::string wait_for(const std::function<bool(const MonitorSnapshot&)>& ready, double timeout_s,
                       const std::string& what);

  MissionMonitor& monitor_;
  Stack& stack_;
  int domain_;
  DemoOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_{false};
  MissionReport state_;
  std::array<BridgeWatch, 2> bridges_;  // left, right
  std::thread heartbeat_;
};

}  // namespace duo::cli::demo
