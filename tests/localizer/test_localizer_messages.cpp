// duo-localizer's messages: the LaserScan layout of our angle convention, the covariance's
// place in ROS's 6x6, the pose's stamp and yaw.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "duo/services/time.hpp"
#include "localizer_messages.hpp"

namespace duo::localizer::app {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(LocalizerMessages, TheScanKeepsTheReadingsInTheirOrderClockwiseFromForward) {
  Revolution rev;
  for (int i = 0; i < kReadingsPerRevolution; ++i) {
    rev.readings[i].range = 1.0 + i * 0.001;
    rev.readings[i].intensity = static_cast<std::uint16_t>(i);
  }
  rev.start_time = 1700000000.25;
  rev.period = 0.2;
  const auto m = to_scan_message(rev, "left/base_scan");
  EXPECT_EQ(m.header().frame_id(), "left/base_scan");
  EXPECT_NEAR(services::to_seconds(m.header().stamp()), rev.start_time, 1e-6);
  ASSERT_EQ(m.ranges().size(), 360u);
  ASSERT_EQ(m.intensities().size(), 360u);
  // ROS's rule: ranges[k] is at angle_min + k * angle_increment. Reading 90 (a quarter turn
  // clockwise: the robot's right) must come out at -pi/2.
  EXPECT_FLOAT_EQ(m.angle_min(), 0.0f);
  EXPECT_NEAR(m.angle_min() + 90 * m.angle_increment(), -kPi / 2, 1e-6);
  EXPECT_FLOAT_EQ(m.ranges()[90], 1.090f);
  EXPECT_FLOAT_EQ(m.intensities()[90], 90.0f);
  EXPECT_NEAR(m.angle_max(), -359 * kPi / 180, 1e-5);
  EXPECT_NEAR(m.time_increment(), 0.2 / 360, 1e-9);
  EXPECT_FLOAT_EQ(m.scan_time(), 0.2f);
  EXPECT_FLOAT_EQ(m.range_min(), 0.12f);
  EXPECT_FLOAT_EQ(m.range_max(), 3.5f);
}

TEST(LocalizerMessages, PoseAndCovarianceInROSsLayout) {
  PoseEstimate e;
  e.pose = {1.5, -2.0, 2.5};
  e.covariance << 1e-4, 2e-5, 3e-6,  //
      2e-5, 4e-4, 5e-6,              //
      3e-6, 5e-6, 9e-5;
  const auto p = to_pose_message(e, 1700000001.5);
  EXPECT_EQ(p.header().frame_id(), "map");
  EXPECT_NEAR(services::to_seconds(p.header().stamp()), 1700000001.5, 1e-6);
  EXPECT_NEAR(to_timed_pose(p).pose.phi, 2.5, 1e-12);
  EXPECT_DOUBLE_EQ(to_timed_pose(p).pose.x, 1.5);

  const auto c = to_pose_with_covariance_message(e, 1700000001.5).pose().covariance();
  EXPECT_DOUBLE_EQ(c[0 * 6 + 0], 1e-4);  // x x
  EXPECT_DOUBLE_EQ(c[0 * 6 + 1], 2e-5);  // x y
  EXPECT_DOUBLE_EQ(c[1 * 6 + 1], 4e-4);  // y y
  EXPECT_DOUBLE_EQ(c[0 * 6 + 5], 3e-6);  // x yaw
  EXPECT_DOUBLE_EQ(c[5 * 6 + 1], 5e-6);  // yaw y
  EXPECT_DOUBLE_EQ(c[5 * 6 + 5], 9e-5);  // yaw yaw
  EXPECT_GE(c[2 * 6 + 2], 1e5);          // z: not estimated
  EXPECT_DOUBLE_EQ(c[0 * 6 + 2], 0.0);
}

TEST(LocalizerMessages, OdometryGivesItsPoseAtItsStamp) {
  nav_msgs::msg::Odometry m;
  m.header().stamp() = services::stamp_from_seconds(1700000002.01);
  m.pose().pose().position().x(0.3);
  m.pose().pose().orientation().z(std::sin(-0.4));
  m.pose().pose().orientation().w(std::cos(-0.4));
  const TimedPose t = to_timed_pose(m);
  EXPECT_NEAR(t.time, 1700000002.01, 1e-6);
  EXPECT_DOUBLE_EQ(t.pose.x, 0.3);
  EXPECT_NEAR(t.pose.phi, -0.8, 1e-12);
}

}  // namespace
}  // namespace duo::localizer::app
