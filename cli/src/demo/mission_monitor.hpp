#pragma once
// The demo's DDS side: what the bridges, controllers and simulator say (bridge_status,
// controller_status, /duo/sim/objects), and what the demo says (/duo/plan, /duo/mission,
// /duo/stop). Callbacks run on DDS threads; everything here is read through snapshots.

#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "duo/common/enum_table.hpp"
#include "duo/controller/agent_state.hpp"
#include "duo/core/plan.hpp"
#include "duo/hardware_bridge/bridge_state.hpp"

namespace duo::cli::demo {

//! What one robot's bridge and controller last said. A state string is parsed once, here, as
//! it arrives; one this build does not know (a newer or broken sender) leaves the state empty,
//! so it counts as neither ready nor a fault (the mission then times out on it, naming it),
//! and is logged once per new string.
struct RobotView {
  std::optional<hardware_bridge::BridgeState> bridge_state;  // none yet, or not one we know
  std::string bridge_state_text;                             // as received, for messages
  std::string bridge_reason;
  bool bridge_stop_engaged{false};      // a /duo/stop is in force at the bridge
  std::vector<double> servo_current_a;  // Present Current each servo read back [A]
  std::optional<controller::AgentState> controller_state;  // none yet, or not one we know
  std::string controller_state_text;                       // as received, for messages
  std::string controller_reason;
  unsigned plan_id{0};
  double tracking_error{0};
  double tracking_error_rms{0};
  double tracking_error_max{0};
};

struct MonitorSnapshot {
  RobotView left, right;
  int objects_total{0};
  int objects_in_net{0};
  bool objects_seen{false};
};

//! MissionState.state on /duo/mission (MissionState.idl); aborted: ended by an interrupt.
enum class MissionPhase { kPlanning, kStarting, kExecuting, kDone, kFailed, kAborted };
constexpr auto enum_table(MissionPhase) {
  using P = MissionPhase;
  return std::array<std::pair<P, const char*>, 6>{{{P::kPlanning, "planning"},
                                                   {P::kStarting, "starting"},
                                                   {P::kExecuting, "executing"},
                                                   {P::kDone, "done"},
                                                   {P::kFailed, "failed"},
                                                   {P::kAborted, "aborted"}}};
}
static_assert(enum_table_complete(enum_table(MissionPhase{}), MissionPhase::kAborted));
//! planning | starting | executing | done | failed | aborted.
const char* to_string(MissionPhase phase);
//! The phase a MissionState.state string names; nullopt for any other string.
std::optional<MissionPhase> parse_mission_phase(std::string_view text);

struct MissionReport {
  std::string scenario;
  MissionPhase state{MissionPhase::kPlanning};
  std::string message;
  unsigned plan_id{0};
  double elapsed{0};
  double progress{0};
  int objects_total{0};
  int objects_in_net{0};
};

class MissionMonitor {
 public:
  //! Joins `domain` as node /duo/demo and subscribes. Throws on a DDS failure.
  explicit MissionMonitor(int domain);
  ~MissionMonitor();
  MissionMonitor(const MissionMonitor&) = delete;
  MissionMonitor& operator=(const MissionMonitor&) = delete;

  MonitorSnapshot snapshot() const;
  //! Waits until `ready` holds for a snapshot (checked on every status that arrives) or
  //! `deadline`; true when it held. Not cut short by SIGINT: the stop waits on it.
  bool wait_until(const std::function<bool(const MonitorSnapshot&)>& ready,
                  std::chrono::steady_clock::time_point deadline) const;

  //! Publishes the plan on /duo/plan (latched) for robots "left" and "right", starting at
  //! the wall-clock instant `start_time` [s since the epoch].
  void publish_plan(const core::Plan& plan, unsigned plan_id, double start_time);
  void publish_mission(const MissionReport& m);
  //! Engages a stop on /duo/stop: bridges zero the wheels, controllers go to `stopped`.
  void publish_stop(const std::string& why);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duo::cli::demo
