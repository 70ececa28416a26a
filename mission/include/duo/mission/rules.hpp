#pragma once
// The mission's rules, apart from DDS and processes so each can be tested on its own: the
// timing of the plan's handshake, how long a bridge may be out, when an input is stale, when
// both controller agents have acknowledged the plan and when both bridges have stopped the
// wheels (docs/operations.md).

#include <optional>
#include <string>

#include "duo/common/config/fields.hpp"
#include "duo/mission/pacing.hpp"
#include "duo/mission/robot_view.hpp"

namespace duo::mission {

//! The mission's timing and tolerances; `mission:` in duo's config file.
struct MissionRules {
  double start_delay{3.0};   // the plan's start after its first publication (--start-in)
  double ack_margin{1.0};    // both agents must have acknowledged this long before the start
  double plan_resend{0.25};  // /duo/plan is re-sent this often until both acknowledge
  double bridge_grace{0.5};  // a bridge may be out (disconnected, fault, re-initialising) this long
  double stale_after{0.5};   // a status or pose older than this ends a running mission
  double stop_timeout{3.0};  // after /duo/stop, for both bridges to report zero torque written
  double settle{5.0};        // after the plan's end, for both agents to report done
  // Preflight.
  double status_max_age{0.5};     // a bridge's or controller's status is fresh within this
  double pose_max_age{0.1};       // the latest pose is fresh within this
  double pose_min_rate{30.0};     // and poses arrive at least this often (topics.md: >= 30 Hz)
  double start_distance{0.10};    // each robot within this of its plan's start position
  double start_heading{0.10};     // and this of its start heading
  double clock_tolerance{0.020};  // each agent's clock within this of ours
  double net_tolerance{0.005};    // the plan's net and the robots' configured net agree within
  PacingLimits pacing;            // when the plan's points are driven (pacing.hpp)

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("start_delay", start_delay, "s", Rule::above_up_to(0, 60),
            "the plan starts this long after it is first published");
    a.field("ack_margin", ack_margin, "s", Rule::above(0),
            "both agents must report the plan accepted this long before its start");
    a.field("plan_resend", plan_resend, "s", Rule::in(0.05, 5),
            "/duo/plan is re-sent this often until both agents acknowledge it");
    a.field("bridge_grace", bridge_grace, "s", Rule::above_up_to(0, 5),
            "a bridge out of `running` for longer ends the mission");
    a.field("stale_after", stale_after, "s", Rule::above_up_to(0, 10),
            "a status or pose not heard for longer ends the mission");
    a.field("stop_timeout", stop_timeout, "s", Rule::above_up_to(0, 30),
            "after /duo/stop, for both bridges to report zero torque written");
    a.field("settle", settle, "s", Rule::above_up_to(0, 600),
            "after the plan's end, for both agents to report done");
    a.field("status_max_age", status_max_age, "s", Rule::above_up_to(0, 10),
            "preflight: a status older than this is not fresh");
    a.field("pose_max_age", pose_max_age, "s", Rule::above_up_to(0, 10),
            "preflight: the latest pose older than this is not fresh");
    a.field("pose_min_rate", pose_min_rate, "Hz", Rule::in(0, 1000),
            "preflight: poses must arrive at least this often");
    a.field("start_distance", start_distance, "m", Rule::above_up_to(0, 10),
            "preflight: each robot within this of its plan's start");
    a.field("start_heading", start_heading, "rad", Rule::above_up_to(0, 3.2),
            "preflight: each robot's heading within this of its plan's start heading");
    a.field("clock_tolerance", clock_tolerance, "s", Rule::above_up_to(0, 10),
            "preflight: each agent's clock offset from this machine's");
    a.field("net_tolerance", net_tolerance, "m", Rule::above_up_to(0, 1),
            "preflight: the plan's net length against the robots' (a warning)");
    a.section("pacing", pacing,
              "each step driven no faster than the wheels can (docs/operations.md)");
    a.check(ack_margin < start_delay, "ack_margin",
            "must be shorter than start_delay (" + config::format_number(start_delay) + " s)");
  }
};

//! One bridge's state over time: once it has been `running`, a bridge that leaves it (a
//! dropout: `disconnected`, then `initializing` while it reopens the port, or a `fault` it
//! reboots out of) is allowed `grace` seconds to come back; `stopped` (a /duo/stop holds its
//! wheels at zero) ends the mission at once. Before its first `running` only `stopped` does
//! (the start's deadline covers a slow start). A state this build does not know counts as
//! neither.
class BridgeWatch {
 public:
  BridgeWatch(std::string robot, double grace_s) : robot_(std::move(robot)), grace_(grace_s) {}
  //! The bridge's latest report at time `now` [s]: why the mission must end, if it must.
  std::optional<std::string> update(const RobotView& view, double now);
  //! Dropouts seen so far that came back within the grace.
  int recovered() const { return recovered_; }

 private:
  std::string robot_;
  double grace_;
  bool ran_{false};                  // it has been `running` once: only then is a dropout one
  std::optional<double> out_since_;  // when it last left `running`
  std::string out_state_, out_reason_;
  int recovered_{0};
};

//! Whether an agent has accepted plan `plan_id`: it reports that id with its plan in hand
//! (waiting, tracking, holding or done). An agent that refused keeps its previous plan id, so
//! it has not, whatever its reason says.
bool has_accepted(const RobotView& view, unsigned plan_id);

//! Whether a bridge has written zero torque after a stop: `stopped` with the stop engaged and
//! both servos reading back zero current.
bool wheels_at_zero(const RobotView& view);

//! How long ago [s] something heard at steady time `heard` was, at `now`; infinite if never.
double age(double heard, double now);

//! A new plan id, never one the robots hold or held: the Unix time in seconds at `now_wall`,
//! or one more than the highest id heard when that is not lower (two missions within a
//! second, or a clock behind). So ids also grow across restarts of every program.
unsigned next_plan_id(double now_wall, unsigned highest_heard);

//! What an agent last said, for a message naming it: "it reports plan 7, stopped: <why>".
std::string agent_said(const RobotView& view);

//! "left" / "right".
inline const char* robot_name(bool left) { return left ? "left" : "right"; }

}  // namespace duo::mission
