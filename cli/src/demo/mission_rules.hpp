#pragma once
// The demo's rules for following a mission, apart from DDS and processes so each can be tested
// on its own: how long a bridge may be out before the mission ends, when both controller agents
// have acknowledged the plan, and when both bridges have stopped the wheels.

#include <optional>
#include <string>

#include "duo/common/config/fields.hpp"
#include "mission_monitor.hpp"

namespace duo::cli::demo {

//! The mission's timing rules (docs/demo.md, "Faults", "The plan's handshake", "Stop").
struct MissionRules {
  double start_delay{3.0};   // the plan's start after its first publication
  double ack_margin{1.0};    // both agents must have acknowledged this long before the start
  double plan_resend{0.25};  // /duo/plan is re-sent this often until both acknowledge
  double bridge_grace{0.5};  // a bridge may be out (disconnected, fault, re-initialising) this long
  double stop_timeout{3.0};  // after /duo/stop, for both bridges to report zero torque written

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
    a.field("stop_timeout", stop_timeout, "s", Rule::above_up_to(0, 30),
            "after /duo/stop, for both bridges to report zero torque written");
    a.check(ack_margin < start_delay, "ack_margin",
            "must be shorter than start_delay (" + config::format_number(start_delay) + " s)");
  }
};

//! One bridge's state over time: once it has been `running`, a bridge that leaves it (a
//! dropout: `disconnected`, then `initializing` while it reopens the port, or a `fault` it
//! reboots out of) is allowed `grace` seconds to come back; `stopped` (a /duo/stop holds its
//! wheels at zero) ends the mission at once. Before its first `running` only `stopped` does
//! (the stack's start deadline covers a slow start). A state the demo does not know counts as
//! neither (docs/demo.md).
class BridgeWatch {
 public:
  BridgeWatch(std::string robot, double grace_s) : robot_(std::move(robot)), grace_(grace_s) {}
  //! The bridge's latest report at wall time `now` [s]: why the mission must end, if it must.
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

}  // namespace duo::cli::demo
