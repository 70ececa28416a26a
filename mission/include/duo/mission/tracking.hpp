#pragma once
// Tracking error as the robots published it: each pose against the plan's reference at the
// same instant (the pose's stamp on the plan's clock), for report.json and the plots.

#include <Eigen/Core>
#include <vector>

#include "duo/core/plan.hpp"
#include "duo/mission/report.hpp"
#include "duo/mission/robot_view.hpp"

namespace duo::mission {

struct ErrorSample {
  double t{0};      // plan time [s]
  double error{0};  // [m] position error
};

struct RobotTrack {
  std::vector<PoseSample> driven;  // the poses within the mission
  std::vector<ErrorSample> errors;
  RobotTracking summary;  // rms and max over `errors`
};

//! The plan's reference position at plan time `t` [s]: linear between its points, its first
//! point before the start, its last after the end (where the agents hold). Needs >= 1 point.
Eigen::Vector2d reference_position(const core::Trajectory& plan, double t);

//! The poses stamped within [start_time, start_time + until] [s since the epoch] against
//! `plan` (plan time 0 at `start_time`).
RobotTrack track(const std::vector<PoseSample>& poses, const core::Trajectory& plan,
                 double start_time, double until);

//! The driven paths as a plan (for core::plot_plan): `reference` with its points replaced by
//! the poses resampled on one time grid (both robots at the same instants, so the net chord
//! means what it does in a plan), every `step` seconds of plan time.
core::Plan driven_plan(const core::Plan& reference, const RobotTrack& left, const RobotTrack& right,
                       double step);

}  // namespace duo::mission
