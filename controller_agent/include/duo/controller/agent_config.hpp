#pragma once
// The controller agent's configuration: one field list per section of duo-controller.yaml
// (deploy/config writes every default out), read, validated and printed by duo::config.
// The robot's physical numbers are not here: they come from the robot description
// (duo::RobotDescription, --robot-description), built into the model by model().

#include <array>
#include <string>
#include <utility>

#include "duo/common/config.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/controller/model_based_controller.hpp"
#include "duo/controller/mrac_controller.hpp"

namespace duo::controller {

enum class ControllerKind { kMrac, kModel };
constexpr auto enum_table(ControllerKind) {
  return std::array{std::pair{ControllerKind::kMrac, "mrac"},
                    std::pair{ControllerKind::kModel, "model"}};
}
static_assert(enum_table_complete(enum_table(ControllerKind{}), ControllerKind::kModel));
inline const char* to_string(ControllerKind k) { return duo::config::enum_name(k); }

//! Where the measured velocity (nu, omega) comes from.
enum class VelocitySource { kOdom, kJointStates };
constexpr auto enum_table(VelocitySource) {
  return std::array{std::pair{VelocitySource::kOdom, "odom"},
                    std::pair{VelocitySource::kJointStates, "joint_states"}};
}
static_assert(enum_table_complete(enum_table(VelocitySource{}), VelocitySource::kJointStates));
inline const char* to_string(VelocitySource s) { return duo::config::enum_name(s); }

//! The `controller:` section: which controller, the partner, the loop.
struct ControllerSettings {
  ControllerKind kind{ControllerKind::kMrac};
  std::string partner;         // "" -> the other of left/right
  bool require_partner{true};  // false: run one robot alone (bench, bring-up)
  double rate_hz{100.0};
  double status_rate_hz{10.0};
  int realtime_priority{0};  // SCHED_FIFO priority of the loop thread; 0 = normal
  double point_offset{0.0};  // the modelled pose point P0 ahead of the axle midpoint [m]
  double net_length{0.0};    // [m] the net this robot carries; 0 = not configured

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("kind", kind, "", {}, "the tracking controller (--controller overrides)");
    a.field("partner", partner, "", {}, "the other agent; \"\" = the other of left/right");
    a.field("require_partner", require_partner, "", {},
            "stop when the partner's controller_status goes silent");
    // Below 10 Hz a cycle would be as long as the 100 ms staleness bounds.
    a.field("rate_hz", rate_hz, "Hz", Rule::in(10, 1000), "the control loop (wheel_torque)");
    a.field("status_rate_hz", status_rate_hz, "Hz", Rule::above_up_to(0, 100), "controller_status");
    a.field("realtime_priority", realtime_priority, "", Rule::in(0, 99),
            "SCHED_FIFO priority of the loop thread, 1-99; 0 = normal scheduling");
    a.field("point_offset", point_offset, "m", Rule::in(-0.5, 0.5),
            "the model's pose point P0 ahead of the wheel axle midpoint");
    // Only reported (controller_status): the mission's preflight warns when a plan's net
    // differs from the one the robots carry. The tracking laws do not use it.
    a.field("net_length", net_length, "m", Rule::in(0, 100),
            "the net this robot carries, reported for the mission's preflight; 0 = not set");
    // The loop publishes controller_status from its cycles, so no faster than them.
    a.check(status_rate_hz <= rate_hz, "status_rate_hz", "must be at most rate_hz");
  }
};

//! When the agent goes to its safe state (zero torque), and how it ends a plan.
struct SafetyConfig {
  double pose_timeout{0.100};
  double velocity_timeout{0.100};
  double partner_timeout{0.300};
  double tracking_error_max{0.20};
  double max_start_delay{120.0};
  double clock_jump{0.100};
  double hold_time{2.0};
  int max_plan_points{20000};

  // Each bounded above too (issue 13): a safety timeout of 1e308 s is one switched off.
  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("pose_timeout", pose_timeout, "s", Rule::above_up_to(0, 10),
            "no pose for longer -> stop");
    a.field("velocity_timeout", velocity_timeout, "s", Rule::above_up_to(0, 10),
            "no wheel odometry for longer -> stop");
    a.field("partner_timeout", partner_timeout, "s", Rule::above_up_to(0, 10),
            "no partner controller_status for longer -> stop");
    a.field("tracking_error_max", tracking_error_max, "m", Rule::above_up_to(0, 10),
            "position error that stops the robot");
    a.field("max_start_delay", max_start_delay, "s", Rule::above_up_to(0, 3600),
            "a plan starting further ahead is refused");
    a.field("clock_jump", clock_jump, "s", Rule::above_up_to(0, 60),
            "wall clock vs steady clock step that invalidates the running plan");
    a.field("hold_time", hold_time, "s", Rule::in(0, 3600),
            "holding the final pose before zero torque");
    a.field("max_plan_points", max_plan_points, "", Rule::in(2, 100000),
            "a plan with more points in a trajectory is refused (the IDL's bound is 100000)");
  }
};

//! The `velocity:` section.
struct VelocityConfig {
  VelocitySource source{VelocitySource::kOdom};

  template <typename Archive>
  void describe(Archive& a) {
    a.field("source", source, "", {},
            "odom (the bridge's twist) or joint_states (the wheel joints of the description)");
  }
};

struct AgentConfig {
  std::string robot;  // --robot, not a key of the file: "left" | "right" (or a deployment's)
  ControllerSettings controller;
  TrackingGains tracking;
  MracGains mrac;
  ModelBasedGains model;
  SafetyConfig safety;
  VelocityConfig velocity;

  template <typename Archive>
  void describe(Archive& a) {
    a.section("controller", controller, "which controller, the partner, the loop");
    a.section("tracking", tracking, "Eq. 19");
    a.section("mrac", mrac, "Eqs. 21-26; [nu channel, omega channel]");
    a.section("model", model, "the model-based controller, Eq. 18");
    a.section("safety", safety, "the safe state (zero torque)");
    a.section("velocity", velocity, "the measured velocity");
  }

  //! The partner's name after defaults; throws std::invalid_argument when it cannot be
  //! derived.
  std::string partner_name() const;
  //! The robot and partner names, which are not file keys: throws std::invalid_argument
  //! when the robot is unset or its own partner.
  void check_names() const;

  //! The controller's model of the described robot, with this config's point_offset.
  RobotParams model_of(const duo::RobotDescription& description) const;
  //! Each controller's whole configuration for the described robot.
  //! What both controllers are told: the model, Eq. 19's gains and the torque limit.
  KnownPlant known_plant(const duo::RobotDescription& description) const;
  MracConfig mrac_config(const duo::RobotDescription& description) const;
  ModelBasedConfig model_based_config(const duo::RobotDescription& description) const;
};

}  // namespace duo::controller
