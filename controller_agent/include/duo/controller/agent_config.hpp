#pragma once
// The controller agent's configuration: a value type with defaults (deploy/config/
// duo-controller.yaml writes them all out), validate(), and a strict YAML reader.

#include <string>

#include "duo/controller/model_based_controller.hpp"
#include "duo/controller/mrac_controller.hpp"
#include "duo/common/config.hpp"

namespace duo::controller {

//! When the agent goes to its safe state (zero torque), and how it ends a plan.
struct SafetyConfig {
  double pose_timeout{0.100};      // [s] no pose for longer -> stop
  double velocity_timeout{0.100};  // [s] no wheel odometry for longer -> stop
  double partner_timeout{0.300};   // [s] no partner controller_status for longer -> stop
  double tracking_error_max{0.20};  // [m] position error that stops the robot
  double max_start_delay{120.0};   // [s] a plan starting further ahead is refused (stale)
  double clock_jump{0.100};        // [s] wall clock vs steady clock drift that stops a plan
  double hold_time{2.0};           // [s] holding the final pose before zero torque
  void validate() const;
};

struct AgentConfig {
  std::string robot;               // "left" | "right" (or a deployment's names)
  std::string partner;             // "" -> the other of left/right
  bool require_partner{true};      // false: run one robot alone (bench, bring-up)
  std::string controller{"mrac"};  // "mrac" | "model"
  double rate_hz{100.0};
  double status_rate_hz{10.0};
  //! SCHED_FIFO priority of the control-loop thread (1-99); 0 keeps normal scheduling.
  int realtime_priority{0};
  std::string velocity_source{"odom"};  // "odom" | "joint_states"
  std::string left_joint{"left_wheel"};   // joint_states names of the wheels
  std::string right_joint{"right_wheel"};
  SafetyConfig safety;
  // The shared parts (robot, tracking gains, torque limit) are kept equal in both.
  ModelBasedConfig model_based;
  MracConfig mrac;

  //! The partner's name after defaults; throws when it cannot be derived.
  std::string partner_name() const;
  //! Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

//! Reads the sections `controller`, `robot`, `tracking`, `limits`, `mrac`, `model`,
//! `safety`, `velocity` over the defaults. Unknown keys are errors (duo::config::ConfigError).
AgentConfig load_agent_config(duo::config::Section root, AgentConfig defaults = {});

}  // namespace duo::controller
