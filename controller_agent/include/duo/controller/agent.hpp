#pragma once
// One robot's controller agent without DDS: it takes plans, pose, wheel velocity, stops and
// the partner's status as they come, and each 100 Hz cycle gives the wheel torques and what
// it is doing. All the safety behaviour of issue 7 lives here so it is tested without DDS;
// duo-controller only converts messages. Not thread-safe: the program serialises calls.
//
// One robot never drives alone: a plan starts only when the partner has reported the same
// plan id accepted (waiting or tracking) on its controller_status by the start time; else
// the agent refuses the start, says why and holds zero torque (docs/control.md, "The start
// handshake"). Once running, a partner that is silent, stopped on its own account, on another
// plan, or idle stops us too.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duo/controller/agent_config.hpp"
#include "duo/controller/agent_state.hpp"
#include "duo/controller/reference.hpp"
#include "duo/controller/tracking_controller.hpp"

namespace duo::controller {

//! A plan as the agent needs it (DuoPlan without the DDS types).
struct AgentPlan {
  std::uint32_t plan_id{0};
  std::string left_robot, right_robot;
  double start_time{0};  // wall clock of point 0 [s since the epoch]
  std::vector<PlanPoint> left, right;
};

//! What the agent takes from its partner's controller_status.
struct PartnerReport {
  AgentState state{AgentState::kStopped};
  std::uint32_t plan_id{0};  // the last plan it accepted
  std::string reason;
};

struct PlanDecision {
  bool accepted{false};
  std::string reason;  // why refused, or what was accepted
};

//! What the agent reports (controller_status without the DDS types and loop stats).
struct AgentStatus {
  AgentState state{AgentState::kIdle};
  std::string reason;
  std::string controller;
  std::uint32_t plan_id{0};
  double plan_time{0};
  double tracking_error{0}, tracking_error_rms{0}, tracking_error_max{0};
  double heading_error{0};
  double net_length{0};  // [m] controller.net_length, reported as configured
  WheelTorques torque;
  bool saturated{false};
  std::optional<AdaptiveState> adaptive;
};

struct AgentOutput {
  WheelTorques torque;    // zero unless tracking or holding
  bool from_pose{false};  // the torque was computed from a pose (else it is the zero command)
  double pose_stamp{0};   // stamp [s] of the pose it was computed from
};

class Agent {
 public:
  using Clock = std::chrono::steady_clock;

  //! Validates the config (duo::config::ConfigError naming the key; std::invalid_argument for
  //! the robot's and partner's names) and models the described robot.
  explicit Agent(AgentConfig config, const duo::RobotDescription& robot = {});
  ~Agent();

  //! A plan from /duo/plan at wall time `wall_now` [s]. Refused when it is not for this robot
  //! and its partner, starts in the past or too far ahead, or has a bad trajectory.
  PlanDecision offer_plan(const AgentPlan& plan, double wall_now, Clock::time_point now);
  //! Pose of P0 [m, m, rad] with its stamp [s], as received at `received`.
  void on_pose(const Vec3& q, double stamp, Clock::time_point received);
  //! (nu, omega) from wheel odometry.
  void on_velocity(const Vec2& v, Clock::time_point received);
  //! /duo/stop (the latched state, docs/control.md): engage -> safe state until a clear; a
  //! clear re-arms the current plan where the robot is still on it (within
  //! safety.tracking_error_max of the reference now), else leaves the agent idle for the next.
  void on_stop(bool engage, const std::string& who, const std::string& why, Clock::time_point now);
  //! The partner agent's controller_status, its state already parsed (the program decides
  //! what a state string it does not know means: see app/messages.hpp).
  void on_partner_status(const PartnerReport& report, Clock::time_point received);

  //! One control cycle.
  AgentOutput step(Clock::time_point now, double wall_now);
  const AgentStatus& status() const { return status_; }
  const AgentConfig& config() const { return config_; }

 private:
  void enter(AgentState s, std::string reason);
  void stop(std::string reason);
  //! The first safety condition that fails now, if any.
  std::optional<std::string> safety_fault(Clock::time_point now, double plan_time) const;
  //! Why the partner is not executing our plan beside us, if it is not.
  std::optional<std::string> partner_fault(Clock::time_point now, double plan_time) const;
  //! The start handshake: why the partner has not accepted our plan, if it has not.
  std::optional<std::string> partner_not_ready(Clock::time_point now) const;
  //! The partner's silence, if it has been silent too long (or never heard).
  std::optional<std::string> partner_silence(Clock::time_point now) const;
  // Right after a clear re-armed us, the partner's own re-arm declined to resume our plan (its
  // robot is off it): the duo cannot drive half a plan, so we do not resume it either.
  bool partner_declined_resume(Clock::time_point now) const;
  void rearm(Clock::time_point now, double wall_now);
  double age(std::optional<Clock::time_point> t, Clock::time_point now) const;

  AgentConfig config_;
  RobotParams model_;
  std::unique_ptr<TrackingController> controller_;
  std::optional<Reference> reference_;
  std::optional<AgentPlan> plan_;
  AgentStatus status_;

  std::optional<Vec3> pose_;
  double pose_stamp_{0};
  std::optional<Clock::time_point> pose_time_, velocity_time_, partner_time_;
  std::optional<Clock::time_point> armed_at_;  // the start, or the clear that re-armed us
  Vec2 velocity_{Vec2::Zero()};
  std::optional<PartnerReport> partner_;  // none until the partner is heard
  bool stop_engaged_{false};
  std::string stop_reason_;
  bool rearm_pending_{false};

  std::optional<Clock::time_point> last_step_;
  double last_plan_time_{0};
  std::optional<Clock::time_point> hold_started_;
  double error_sq_sum_{0};
  long error_samples_{0};
};

}  // namespace duo::controller
