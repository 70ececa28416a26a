#pragma once
// A revolution's readings as points in base_footprint at one instant, each moved by the robot's
// motion during the revolution (undistortion): the LDS-01 takes 0.2 s a turn, in which a robot
// turning at 1 rad/s turns 0.2 rad, so without this the scan would smear. What the matcher fits.

#include <span>
#include <vector>

#include "duo/common/robot_description.hpp"
#include "duo/core/geometry.hpp"
#include "duo/localizer/matcher_config.hpp"
#include "duo/localizer/odometry_history.hpp"
#include "duo/localizer/revolution.hpp"

namespace duo::localizer {

struct ScanPoint {
  core::Vec2 position{core::Vec2::Zero()};  // [m] in base_footprint at ScanPoints::time
  int index{0};                             // the reading's index in its revolution (0..359)
};

struct ScanPoints {
  std::vector<ScanPoint> points;
  double time{0.0};  // [s] the instant the points are for (the reference time)
  //! Points whose reading instant the odometry did not cover: each was moved by the motion to
  //! the covered instant nearest its own (none if the odometry was empty or undistortion off).
  int uncovered{0};
  //! False when the odometry did not cover the reference time itself: the nearest covered
  //! instant stood in for it (the points are then where the robot was at that instant).
  bool reference_covered{true};

  std::vector<core::Vec2> positions() const;
};

//! The valid readings of `revolution` (Revolution::valid), every `config.decimation`-th, as
//! points in base_footprint at `reference_time` (normally revolution.end_time()).
//!
//! Reading i is a point at Revolution::angle(i) and its range in the scanner frame, put into
//! base_footprint by `scanner` (the mount pose), then moved by the odometry's motion from its
//! instant reading_time(i) to `reference_time`: p_ref = between(odom(t_ref), odom(t_i)) * p_i.
//! An instant the odometry does not cover (OdometryHistory::at gives nothing: before its
//! oldest sample, or beyond its extrapolation) is clamped to the nearest covered one, its
//! oldest or newest sample: the robot is taken as still outside what odometry knows. Such
//! points are counted in `uncovered`. An empty history, or `config.undistort` off, leaves every
//! point where the scanner saw it (and counts them all uncovered when the history is empty and
//! undistortion is on).
ScanPoints scan_points(const Revolution& revolution, const MountPose& scanner,
                       const OdometryHistory& odometry, double reference_time,
                       const ScanPointsConfig& config = {});

//! Drops the points that fall on the other robot, which is not in the map: with the robot at
//! `pose_guess` (map frame), a point within `radius` + `margin` of `other_centre` (the other
//! robot's map position) is removed. Returns how many were removed.
int drop_points_near(ScanPoints& scan, const core::Pose2& pose_guess,
                     const core::Vec2& other_centre, double radius, double margin);

}  // namespace duo::localizer
