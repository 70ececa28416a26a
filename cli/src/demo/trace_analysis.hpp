#pragma once
// What the simulator's trace (docs/simulator.md, "Trace file") says about a mission: where the
// robots really went, how far that was from the plan's reference at the same instant, and
// where the objects ended.

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/plan.hpp"
#include "duo/mission/robot_view.hpp"

namespace duo::cli::demo {

//! A trace that cannot be read: what() names the file and line.
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TraceSample {
  double t{0};  // simulated time since the simulator's start [s]
  core::Pose2 left, right;
  // The torque each wheel applied (after the emulated motor's limits) [N m]: left, right.
  std::array<double, 2> left_wheel_torque{}, right_wheel_torque{};
  std::vector<core::Vec2> net;  // the net's joints, from the left robot to the right one
};

struct Trace {
  std::vector<TraceSample> samples;
  std::vector<core::Vec2> final_objects;  // object centres on the last line
};

//! Reads a trace file. A last line cut short (the simulator killed mid-write) is skipped.
Trace read_trace(const std::filesystem::path& file);

struct TrackingError {
  double rms_m{0};
  double max_m{0};
  int samples{0};
};

//! Tracking error of one robot over [0, mission_end] of plan time, against the reference of
//! duo::mission::reference_position (linear, held at the ends). `plan_offset` maps the
//! trace's time onto plan time: plan_time = t - plan_offset.
TrackingError tracking_error(const Trace& trace, bool left, const core::Trajectory& reference,
                             double plan_offset, double mission_end);

struct LocalisationError {
  double rms_m{0};
  double max_m{0};
  double heading_rms_rad{0};
  int samples{0};
};

//! How far the published poses (a localiser's) were from the simulator's truth at their own
//! stamps: a pose stamped T is compared with the trace at T - `trace_epoch` (the wall time of
//! the trace's t = 0), interpolated between its samples; poses outside the trace are skipped.
LocalisationError localisation_error(const Trace& trace, bool left,
                                     const std::vector<duo::mission::PoseSample>& poses,
                                     double trace_epoch);

//! Each wheel's applied torque against plan time over [0, mission_end], with the controllers'
//! saturation limit (+-`torque_limit`) drawn as two lines; PNG or SVG by `out`'s extension.
//! Throws core::PlotError.
void plot_wheel_torques(const Trace& trace, double plan_offset, double mission_end,
                        double torque_limit, const std::string& title,
                        const std::filesystem::path& out);

//! The net as it lay every `every_s` of plan time over [0, mission_end] (and at the end).
std::vector<std::vector<core::Vec2>> net_shapes(const Trace& trace, double plan_offset,
                                                double mission_end, double every_s);

//! The executed trajectories as a plan (for plotting over the map): points every
//! `step_time` of plan time from 0 to `mission_end`.
core::Plan executed_plan(const Trace& trace, const core::Plan& planned, double plan_offset,
                         double mission_end);

//! The driven trajectories at the points of `sent` (the plan as driven, its points at their
//! paced times): each robot's simulated pose at each point's time, interpolated between the
//! trace's samples, so the paths compare point for point with the plan (its costs, Fig. 5f).
//! Points after the trace's end are left out: a mission that ended early drove fewer.
core::Plan driven_at_plan_points(const Trace& trace, const core::Plan& sent, double plan_offset);

}  // namespace duo::cli::demo
