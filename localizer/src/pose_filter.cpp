#include "duo/localizer/pose_filter.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "duo/common/config.hpp"

namespace duo::localizer {

using core::Pose2;
using core::wrap_angle;

namespace {

Pose2 inverse(const Pose2& p) { return between(p, Pose2{}); }

//! The pose `from` moved by the odometry motion `delta` (given in from's frame), and the
//! covariance propagated: F P F' + Q, F the Jacobian of from (+) delta with respect to `from`,
//! Q the odometry's noise for that motion.
Eigen::Matrix3d propagate(const Eigen::Matrix3d& covariance, const Pose2& from, const Pose2& delta,
                          const FilterConfig& config) {
  const double c = std::cos(from.phi), s = std::sin(from.phi);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -s * delta.x - c * delta.y;
  f(1, 2) = c * delta.x - s * delta.y;
  const double driven = std::hypot(delta.x, delta.y);
  const double turned = std::abs(delta.phi);
  const double sp = config.odom_position_noise * driven;
  const double sh = config.odom_heading_noise * turned + config.odom_heading_drift * driven;
  const Eigen::Vector3d q(sp * sp, sp * sp, sh * sh);
  return f * covariance * f.transpose() + Eigen::Matrix3d(q.asDiagonal());
}

}  // namespace

PoseFilter::PoseFilter(FilterConfig config) : config_(config) {
  config::validate(config_, "localizer", "filter");
}

void PoseFilter::reset(const Pose2& pose, const Eigen::Matrix3d& covariance,
                       const TimedPose& odom) {
  map_from_odom_ = compose(pose, inverse(odom.pose));
  blend_from_ = map_from_odom_;
  blend_start_ = odom.time;
  odom_at_update_ = odom;
  covariance_ = covariance;
  initialised_ = true;
}

Pose2 PoseFilter::published_correction(double time) const {
  if (config_.blend_time <= 0) return map_from_odom_;
  const double u = std::clamp((time - blend_start_) / config_.blend_time, 0.0, 1.0);
  if (u >= 1.0) return map_from_odom_;
  return core::interpolate(blend_from_, map_from_odom_, u);
}

PoseEstimate PoseFilter::predict(const TimedPose& odom, bool blended) const {
  const Pose2 correction = blended ? published_correction(odom.time) : map_from_odom_;
  PoseEstimate e;
  e.pose = compose(correction, odom.pose);
  const Pose2 at_update = compose(map_from_odom_, odom_at_update_.pose);
  e.covariance =
      propagate(covariance_, at_update, between(odom_at_update_.pose, odom.pose), config_);
  return e;
}

Eigen::Matrix3d PoseFilter::floored(const Eigen::Matrix3d& measured_covariance) const {
  Eigen::Matrix3d r = measured_covariance;
  const double p2 = config_.match_position_std * config_.match_position_std;
  const double h2 = config_.match_heading_std * config_.match_heading_std;
  r(0, 0) = std::max(r(0, 0), p2);
  r(1, 1) = std::max(r(1, 1), p2);
  r(2, 2) = std::max(r(2, 2), h2);
  return r;
}

FilterUpdate PoseFilter::innovation(const Pose2& measured,
                                    const Eigen::Matrix3d& measured_covariance,
                                    const TimedPose& odom_at_scan) const {
  const PoseEstimate prior = predict(odom_at_scan, false);
  FilterUpdate u;
  u.innovation = {measured.x - prior.pose.x, measured.y - prior.pose.y,
                  wrap_angle(measured.phi - prior.pose.phi)};
  const Eigen::Matrix3d s = prior.covariance + floored(measured_covariance);
  u.mahalanobis2 = u.innovation.dot(s.ldlt().solve(u.innovation));
  return u;
}

FilterUpdate PoseFilter::update(const Pose2& measured, const Eigen::Matrix3d& measured_covariance,
                                const TimedPose& odom_at_scan, double now_odom_time) {
  const PoseEstimate prior = predict(odom_at_scan, false);
  const Eigen::Matrix3d r = floored(measured_covariance);
  const Eigen::Matrix3d s = prior.covariance + r;
  const Eigen::Matrix3d k = prior.covariance * s.inverse();
  FilterUpdate u = innovation(measured, measured_covariance, odom_at_scan);
  const Eigen::Vector3d step = k * u.innovation;
  const Pose2 posterior{prior.pose.x + step.x(), prior.pose.y + step.y(),
                        wrap_angle(prior.pose.phi + step.z())};
  blend_from_ = published_correction(now_odom_time);
  blend_start_ = now_odom_time;
  map_from_odom_ = compose(posterior, inverse(odom_at_scan.pose));
  odom_at_update_ = odom_at_scan;
  const Eigen::Matrix3d joseph = Eigen::Matrix3d::Identity() - k;
  covariance_ = joseph * prior.covariance * joseph.transpose() + k * r * k.transpose();
  return u;
}

}  // namespace duo::localizer
