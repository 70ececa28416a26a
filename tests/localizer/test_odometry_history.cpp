#include <gtest/gtest.h>

#include <numbers>

#include "duo/localizer/odometry_history.hpp"

namespace {

using duo::core::Pose2;
using duo::localizer::between;
using duo::localizer::compose;
using duo::localizer::OdometryHistory;
using duo::localizer::TimedPose;
constexpr double kPi = std::numbers::pi;

void expect_pose(const Pose2& a, const Pose2& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(duo::core::wrap_angle(a.phi - b.phi), 0.0, tol);
}

TEST(PoseAlgebra, BetweenUndoesCompose) {
  const Pose2 a{1.0, -2.0, 2.5}, d{0.3, 0.1, -0.4};
  expect_pose(between(a, compose(a, d)), d);
  expect_pose(compose(a, between(a, Pose2{4, 5, -3})), Pose2{4, 5, -3});
  expect_pose(compose(Pose2{0, 0, kPi / 2}, Pose2{1, 0, 0}), Pose2{0, 1, kPi / 2});
}

TEST(OdometryHistory, InterpolatesAndExtrapolatesABoundedTime) {
  OdometryHistory h(2.0, 0.05);
  EXPECT_FALSE(h.at(0.0).has_value());
  h.add({10.0, {0, 0, 3.1}});
  h.add({10.1, {0.1, 0, -3.1}});  // heading across +-pi: the short way
  expect_pose(*h.at(10.05), Pose2{0.05, 0, kPi});
  expect_pose(*h.at(10.14), Pose2{0.14, 0, duo::core::wrap_angle(3.1 + 1.4 * (2 * kPi - 6.2))});
  EXPECT_FALSE(h.at(10.16).has_value());  // beyond the extrapolation bound
  EXPECT_FALSE(h.at(9.99).has_value());   // before the history
}

TEST(OdometryHistory, DropsOldAndOutOfOrderSamplesAndRestartsAfterAGap) {
  OdometryHistory h(1.0, 0.05);
  for (int i = 0; i <= 30; ++i) h.add({i * 0.1, {i * 0.01, 0, 0}});
  EXPECT_NEAR(*h.oldest_time(), 2.0, 1e-9);
  h.add({2.5, {99, 99, 0}});  // older than the newest: ignored
  expect_pose(h.newest()->pose, Pose2{0.30, 0, 0});
  h.add({10.0, {5, 5, 0}});  // a gap longer than the span: a new history
  EXPECT_NEAR(*h.oldest_time(), 10.0, 1e-12);
  expect_pose(*h.at(10.0), Pose2{5, 5, 0});
}

}  // namespace
