#include <gtest/gtest.h>

#include <cmath>

#include "duo/localizer/pose_filter.hpp"

namespace {

using duo::core::Pose2;
using duo::localizer::compose;
using duo::localizer::FilterConfig;
using duo::localizer::PoseFilter;
using duo::localizer::TimedPose;

const Eigen::Matrix3d kStartCov = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
const Eigen::Matrix3d kMatchCov = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();

void expect_pose(const Pose2& a, const Pose2& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(duo::core::wrap_angle(a.phi - b.phi), 0.0, tol);
}

TEST(PoseFilter, BetweenScansThePoseMovesExactlyAsTheOdometry) {
  PoseFilter f;
  const Pose2 map_start{2.0, 1.0, 0.5};
  const TimedPose odom0{10.0, {5.0, -3.0, -1.0}};  // the odometry frame is anywhere
  f.reset(map_start, kStartCov, odom0);
  const Pose2 delta{0.3, 0.05, 0.2};  // motion in the robot's frame
  const TimedPose odom1{10.5, compose(odom0.pose, delta)};
  expect_pose(f.predict(odom1).pose, compose(map_start, delta), 1e-12);
  // The covariance grows with the motion.
  EXPECT_GT(f.predict(odom1).covariance.trace(), kStartCov.trace());
}

TEST(PoseFilter, ACorrectionBlendsInWithoutAStep) {
  FilterConfig config;
  config.blend_time = 0.2;
  PoseFilter f(config);
  const TimedPose odom0{0.0, {0, 0, 0}};
  f.reset({0, 0, 0}, kStartCov, odom0);
  const TimedPose at_scan{1.0, {0.2, 0, 0}};
  const TimedPose now{1.02, {0.204, 0, 0}};
  const Pose2 before = f.predict(now).pose;
  f.update({0.22, 0.01, 0.0}, kMatchCov, at_scan, now.time);  // 2 cm and 1 cm off
  // At the instant it is applied the published pose has not moved; the estimate has.
  expect_pose(f.predict(now).pose, before, 1e-12);
  EXPECT_GT(f.predict(now, false).pose.x, before.x + 0.005);
  // Half way through the blend it is half way; after it, the filter's own estimate.
  const TimedPose mid{1.12, {0.224, 0, 0}};
  const Pose2 full = f.predict(mid, false).pose;
  const Pose2 old_way{0.224, 0, 0};
  EXPECT_NEAR(f.predict(mid).pose.x, (full.x + old_way.x) / 2, 1e-6);  // up to the heading's lever
  const TimedPose after{1.3, {0.26, 0, 0}};
  expect_pose(f.predict(after).pose, f.predict(after, false).pose, 1e-12);
}

TEST(PoseFilter, MatchesPullABiasedOdometryBackToTheTruth) {
  // The odometry reads 2 % short and turns 1 % more than the robot does; the matches are
  // the truth with 5 mm of scatter.
  PoseFilter f;
  Pose2 truth{0, 0, 0}, odom{0, 0, 0};
  f.reset(truth, kStartCov, {0.0, odom});
  std::uint32_t seed = 7;
  const auto noise = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (static_cast<double>(seed >> 8) / (1u << 24) - 0.5) * 0.01;
  };
  double worst_late = 0.0;
  for (int k = 1; k <= 300; ++k) {  // 60 s at 5 Hz, driving a circle of 0.2 m/s
    const Pose2 step{0.04, 0.0, 0.02};
    truth = compose(truth, step);
    odom = compose(odom, Pose2{0.04 * 0.98, 0.0, 0.02 * 1.01});
    const TimedPose at{k * 0.2, odom};
    f.update({truth.x + noise(), truth.y + noise(), truth.phi + noise()}, kMatchCov, at, at.time);
    const Pose2 est = f.predict(at, false).pose;
    if (k > 100) worst_late = std::max(worst_late, std::hypot(est.x - truth.x, est.y - truth.y));
  }
  EXPECT_LT(worst_late, 0.01);
}

TEST(PoseFilter, RefusesABadConfig) {
  FilterConfig config;
  config.blend_time = -1;
  EXPECT_THROW(PoseFilter{config}, duo::config::ConfigError);
}

}  // namespace
