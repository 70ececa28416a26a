#pragma once
// What the simulator's trace (docs/simulator.md, "Trace file") says about a mission: where the
// robots really went, how far that was from the plan's reference at the same instant, and
// where the objects ended.

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/plan.hpp"

namespace duo::cli::demo {

//! A trace that cannot be read: what() names the file and line.
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TraceSample {
  double t{0};  // simulated time since the simulator's start [s]
  core::Pose2 left, right;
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

//! The reference position of `trajectory` at `plan_time` [s since the plan's start]: linear
//! between points, the first point before the start and the last after the end (the
//! controllers hold the start pose while waiting and the goal while holding).
core::Vec2 reference_at(const core::Trajectory& trajectory, double plan_time);

//! Tracking error of one robot over [0, mission_end] of plan time. `plan_offset` maps the
//! trace's time onto plan time: plan_time = t - plan_offset.
TrackingError tracking_error(const Trace& trace, bool left, const core::Trajectory& reference,
                             double plan_offset, double mission_end);

//! The executed trajectories as a plan (for plotting over the map): points every
//! `step_time` of plan time from 0 to `mission_end`.
core::Plan executed_plan(const Trace& trace, const core::Plan& planned, double plan_offset,
                         double mission_end);

//! Objects counted delivered by cli.md: centre within `net_length` of the goals' midpoint.
int delivered_objects(const std::vector<core::Vec2>& objects, const core::Pose2& goal_left,
                      const core::Pose2& goal_right, double net_length);

}  // namespace duo::cli::demo
