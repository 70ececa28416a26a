#pragma once
// Scan matching on the known map: the pose at which a scan's points lie on the map's walls.
// Each point's residual is the map's signed distance field at the point (0 on an obstacle's
// edge), minimised over (x, y, phi) by Levenberg-Marquardt with a robust loss (docs/
// localization.md, "Scan matching"). DDS-free; the localiser calls it at every revolution.

#include <Eigen/Core>
#include <span>

#include "duo/core/distance_field.hpp"
#include "duo/core/geometry.hpp"
#include "duo/localizer/matcher_config.hpp"
#include "duo/localizer/scan_points.hpp"

namespace duo::localizer {

struct MatchResult {
  core::Pose2 pose;  // map frame: the robot's base_footprint at the points' instant
  //! Of (x, y, phi) [m^2, m rad, rad^2]: sigma^2 H^-1, H the Gauss-Newton information of the
  //! points in the fit, sigma their RMS residual (at least MatcherConfig::min_sigma). It
  //! treats the points' errors as independent, which they are not quite (the map's cells):
  //! read it as a shape and a lower bound. With 3 points or fewer in the fit: 1e6 I (unknown).
  Eigen::Matrix3d covariance{1e6 * Eigen::Matrix3d::Identity()};
  //! Matched fraction: the points given within inlier_band of the map at `pose`, over all the
  //! points given (not over those in the fit, so a pose that leaves most points off the map
  //! cannot score well on the few that remain). 0..1.
  double quality{0.0};
  //! The points given that lie inside an obstacle or off the map by more than inlier_band:
  //! beams that went through a wall, which no unmapped object explains (it would shorten a
  //! beam, not lengthen it). Near 0 at a right pose, even in clutter; a wrong pose has many.
  double behind_walls{0.0};
  int points_given{0};  // points handed to match()
  int points_used{0};   // in the fit at the end: |residual| within outlier_gate
  int inliers{0};       // |residual| within inlier_band
  double rms{0.0};      // [m] RMS residual of the points in the fit
  int iterations{0};
  //! The step fell below step_tolerance with the gate at outlier_gate and at least min_points
  //! in the fit. False: iterations ran out, or too few points (then `pose` is the best seen).
  bool converged{false};
  //! Degeneracy. The information J^T J of the points in the fit, per point, with phi in
  //! radians at a lever of 1 m (each row's position part is the field's unit gradient):
  //! `min_eigenvalue` is its smallest eigenvalue and `weakest` the direction (x, y, phi) the
  //! scan constrains least; `translation_constraint` is the smallest eigenvalue of its
  //! (x, y) block, 0..0.5: about 0.5 in a room that walls in every direction, near 0 in a
  //! long featureless corridor (which fixes only the across direction).
  double min_eigenvalue{0.0};
  double translation_constraint{0.0};
  Eigen::Vector3d weakest{Eigen::Vector3d::Zero()};
};

class ScanMatcher {
 public:
  //! Keeps a reference to `field`: it must outlive the matcher. Validates `config`
  //! (throws config::ConfigError).
  ScanMatcher(const core::DistanceField& field, MatcherConfig config);
  ScanMatcher(core::DistanceField&&, MatcherConfig) = delete;  // it would dangle

  //! The pose near `initial` that puts `points_in_base` (base_footprint) on the map. The gate
  //! starts at initial_gate and halves each iteration down to outlier_gate, so far points pull
  //! at first and outliers drop out as the fit closes in.
  MatchResult match(std::span<const core::Vec2> points_in_base, const core::Pose2& initial) const;
  MatchResult match(const ScanPoints& scan, const core::Pose2& initial) const;
  //! The result's measures at `pose` without moving it (quality, residuals, information):
  //! what the scan says of a pose from elsewhere (the odometry's prediction, say).
  MatchResult assess(std::span<const core::Vec2> points_in_base, const core::Pose2& pose) const;

  const MatcherConfig& config() const { return config_; }
  const core::DistanceField& field() const { return field_; }

 private:
  struct Normal;  // the normal equations at one pose
  Normal evaluate(std::span<const core::Vec2> points, const core::Pose2& pose, double gate) const;
  MatchResult measure(std::span<const core::Vec2> points, const core::Pose2& pose) const;

  const core::DistanceField& field_;
  MatcherConfig config_;
};

}  // namespace duo::localizer
