#pragma once
// The fusion of scan matches with wheel odometry: a small extended Kalman filter on the robot's
// map pose, whose state is kept as the correction from the odometry frame to the map
// (map_from_odom, as ROS's map -> odom transform). Between scans the pose is that correction
// applied to the newest odometry, so it moves exactly as the wheels say; each scan match
// updates the correction, and the published correction moves to the new one over
// `blend_time` rather than at once, so the controller never feels a step (docs/localization.md).

#include <Eigen/Core>
#include <optional>

#include "duo/common/config/fields.hpp"
#include "duo/core/geometry.hpp"
#include "duo/localizer/odometry_history.hpp"

namespace duo::localizer {

struct FilterConfig {
  double odom_position_noise{0.03};  // std dev [m] per metre driven
  double odom_heading_noise{0.03};   // std dev [rad] per radian turned
  double odom_heading_drift{0.02};   // std dev [rad] per metre driven
  double match_position_std{0.005};  // least std dev [m] of a scan match's position
  double match_heading_std{0.004};   // least std dev [rad] of a scan match's heading
  double blend_time{0.2};            // [s] a correction takes to reach the published pose

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("odom_position_noise", odom_position_noise, "m/m", Rule::above_up_to(0, 1),
            "wheel odometry's position error per metre driven (1 sigma)");
    a.field("odom_heading_noise", odom_heading_noise, "rad/rad", Rule::above_up_to(0, 1),
            "wheel odometry's heading error per radian turned (1 sigma)");
    a.field("odom_heading_drift", odom_heading_drift, "rad/m", Rule::above_up_to(0, 1),
            "wheel odometry's heading error per metre driven (1 sigma)");
    a.field("match_position_std", match_position_std, "m", Rule::above_up_to(0, 1),
            "a scan match's position is never trusted more than this (1 sigma)");
    a.field("match_heading_std", match_heading_std, "rad", Rule::above_up_to(0, 1),
            "a scan match's heading is never trusted more than this (1 sigma)");
    a.field("blend_time", blend_time, "s", Rule::in(0, 2),
            "a correction reaches the published pose over this time (0: at once)");
  }
};

struct PoseEstimate {
  core::Pose2 pose;
  Eigen::Matrix3d covariance{Eigen::Matrix3d::Zero()};  // of (x, y, phi)
};

//! What an update did: the innovation (measurement minus prediction) and how it was judged.
struct FilterUpdate {
  Eigen::Vector3d innovation{Eigen::Vector3d::Zero()};  // (dx, dy, dphi) in the map frame
  double mahalanobis2{0.0};                             // innovation' S^-1 innovation
};

class PoseFilter {
 public:
  //! Throws config::ConfigError when the config breaks its rules.
  explicit PoseFilter(FilterConfig config = {});

  //! Starts at `pose` (map) with `covariance`, the robot's odometry then being `odom`.
  void reset(const core::Pose2& pose, const Eigen::Matrix3d& covariance, const TimedPose& odom);
  bool initialised() const { return initialised_; }

  //! The pose at an instant whose odometry is `odom` (newer than the last update): the
  //! correction (blended, see the header) applied to it, with the covariance grown by the
  //! odometry's noise since the last update. `blended` false gives the filter's own estimate.
  PoseEstimate predict(const TimedPose& odom, bool blended = true) const;

  //! Fuses a scan match `measured` (with its covariance, floored by the config) taken at the
  //! instant of `odom_at_scan`, applied from the instant `now_odom_time` on (the blend starts
  //! there: poses before it were already published). Returns the innovation.
  FilterUpdate update(const core::Pose2& measured, const Eigen::Matrix3d& measured_covariance,
                      const TimedPose& odom_at_scan, double now_odom_time);

  //! The innovation a measurement would have, without fusing it (the jump check).
  FilterUpdate innovation(const core::Pose2& measured, const Eigen::Matrix3d& measured_covariance,
                          const TimedPose& odom_at_scan) const;

  const FilterConfig& config() const { return config_; }

 private:
  Eigen::Matrix3d floored(const Eigen::Matrix3d& measured_covariance) const;
  core::Pose2 published_correction(double time) const;

  FilterConfig config_;
  bool initialised_{false};
  core::Pose2 map_from_odom_;  // the filter's correction
  core::Pose2 blend_from_;     // the published correction when the last update came
  double blend_start_{0.0};    // [s] odometry time the blend began
  TimedPose odom_at_update_;   // the odometry at the last update's instant
  Eigen::Matrix3d covariance_{Eigen::Matrix3d::Zero()};  // of the pose at that instant
};

}  // namespace duo::localizer
