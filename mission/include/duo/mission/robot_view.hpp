#pragma once
// What the mission client knows of the duo: each robot's bridge, controller, localiser and pose
// as last heard, with when each was heard, and the simulator's objects where a simulator runs.
// A value type, filled by the DDS adapter (cli/src/mission/status_intake.cpp, for duo mission
// and duo status) and read by the rules here and by duo status's board.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "duo/controller/agent_state.hpp"
#include "duo/hardware_bridge/bridge_state.hpp"
#include "duo/mission/phase.hpp"

namespace duo::mission {

//! One pose as the localiser (or the simulator) published it.
struct PoseSample {
  double stamp{0};  // the time the pose is for [s since the epoch, the publisher's clock]
  double x{0}, y{0}, phi{0};
};

//! What one controller agent had learned at one status (duo_msgs/ControllerStatus): MRAC's
//! estimates of the load, for the report's charts.
struct EstimateSample {
  unsigned plan_id{0};
  double plan_time{0};   // [s] into that plan
  double payload_kg{0};  // payload_mass_estimate
  double drag_n{0};      // drag_force_estimate
  // Objects in the net when the status arrived (/duo/sim/objects); -1: unknown (no simulator).
  int objects_in_net{-1};
};

//! One Dynamixel servo's health, as its bridge last read it (duo_msgs/ServoStatus).
struct ServoView {
  unsigned id{0};
  std::string joint;
  double temperature_c{0};
  double voltage_v{0};
  double current_a{0};             // Present Current [A]
  std::uint8_t hardware_error{0};  // Hardware Error Status bits
  bool alert{false};
};

//! A fixed-rate loop's period statistics over its recent window (duo_msgs/LoopStats) [s].
struct LoopView {
  double rate_hz{0};
  double period_p50{0};
  double period_p99{0};
  double period_max{0};
  std::uint64_t overruns{0};
};

//! What one robot's bridge, controller and localiser last said. A state string is parsed once,
//! as it arrives; one this build does not know (a newer or broken sender) leaves the state
//! empty, so it counts as neither ready nor a fault (a deadline then names it).
//! The `*_heard` times are this machine's steady clock [s] at reception; 0: never.
struct RobotView {
  std::optional<hardware_bridge::BridgeState> bridge_state;  // none yet, or not one we know
  std::string bridge_state_text;                             // as received, for messages
  std::string bridge_reason;
  bool bridge_stop_engaged{false};  // a /duo/stop is in force at the bridge
  std::vector<ServoView> servos;    // as each servo read back
  LoopView bridge_cycle;
  std::uint64_t bus_errors{0};  // CRC, timeout and framing errors since the bridge started
  std::uint64_t bus_retries{0};
  double bridge_heard{0};

  std::optional<controller::AgentState> controller_state;  // none yet, or not one we know
  std::string controller_state_text;                       // as received, for messages
  std::string controller_reason;
  std::string controller_law;  // "mrac" | "model"
  unsigned plan_id{0};
  double tracking_error{0};
  double tracking_error_rms{0};
  double tracking_error_max{0};
  double net_length{0};             // [m] the net its agent is configured for; 0: not configured
  double payload_mass_estimate{0};  // [kg] extra mass carried, as its agent estimates it
  double drag_force_estimate{0};    // [N] extra longitudinal drag, as its agent estimates it
  bool torque_saturated{false};     // its last command hit the torque limit
  double controller_heard{0};

  std::string localizer_state_text;  // waiting | initializing | tracking | lost
  std::string localizer_reason;
  double match_quality{0};  // of its last scan: the fraction of used beams within the band
  unsigned beams_used{0};
  double scan_rate_hz{0};
  double localizer_heard{0};

  std::optional<PoseSample> pose;
  double pose_heard{0};
  double pose_since{0};    // when the current stream of poses began (none missing 0.5 s)
  double pose_rate_hz{0};  // over the last second of poses
};

struct MonitorSnapshot {
  RobotView left, right;
  int objects_total{0};
  int objects_in_net{0};
  bool objects_seen{false};                // a simulator publishes /duo/sim/objects
  unsigned highest_plan_id{0};             // the highest plan id heard on /duo/plan or a controller
  std::optional<MissionProgress> mission;  // the latest /duo/mission, from whoever runs one
  double mission_heard{0};
  double taken{0};  // steady clock [s] when the snapshot was taken

  const RobotView& robot(bool left_robot) const { return left_robot ? left : right; }
};

}  // namespace duo::mission
