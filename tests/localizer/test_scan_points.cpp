// A revolution turned into points in base_footprint: the angle convention and the mount, the
// valid readings and their indices, decimation, the undistortion by odometry (against a map:
// undistorted points lie on its walls, distorted ones do not) and what odometry does not cover,
// and the points dropped on the other robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/localizer/scan_points.hpp"
#include "synthetic_scan.hpp"

namespace {

using duo::MountPose;
using duo::core::Pose2;
using duo::core::Vec2;
using duo::localizer::OdometryHistory;
using duo::localizer::Revolution;
using duo::localizer::scan_points;
using duo::localizer::ScanPoints;
using duo::localizer::ScanPointsConfig;
using namespace duo::test;

constexpr double kPi = std::numbers::pi;
const MountPose kWafflePi{-0.064, 0.0, 0.0};

Revolution only(std::initializer_list<std::pair<int, double>> readings) {
  Revolution rev;
  rev.start_time = 50.0;
  for (const auto& [i, r] : readings) rev.readings[static_cast<std::size_t>(i)].range = r;
  return rev;
}

void expect_near(const Vec2& a, const Vec2& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
}

TEST(ScanPoints, ReadingsTurnClockwiseFromTheScannersForwardAndGoThroughTheMount) {
  const Revolution rev = only({{0, 1.0}, {90, 1.0}, {180, 2.0}, {270, 1.0}});
  const ScanPoints s = scan_points(rev, kWafflePi, OdometryHistory{}, rev.end_time(),
                                   ScanPointsConfig{.undistort = false});
  ASSERT_EQ(s.points.size(), 4u);
  expect_near(s.points[0].position, Vec2(0.936, 0.0));    // ahead
  expect_near(s.points[1].position, Vec2(-0.064, -1.0));  // 90 clockwise: the right
  expect_near(s.points[2].position, Vec2(-2.064, 0.0));   // behind
  expect_near(s.points[3].position, Vec2(-0.064, 1.0));   // the left
  EXPECT_EQ(s.points[1].index, 90);
  EXPECT_EQ(s.uncovered, 0);
  EXPECT_TRUE(s.reference_covered);

  // A scanner mounted turned a quarter left: its forward is the robot's left.
  const ScanPoints turned = scan_points(rev, MountPose{0.1, 0.2, kPi / 2}, OdometryHistory{},
                                        rev.end_time(), ScanPointsConfig{.undistort = false});
  expect_near(turned.points[0].position, Vec2(0.1, 1.2));
  expect_near(turned.points[1].position, Vec2(1.1, 0.2));
}

TEST(ScanPoints, KeepsOnlyValidReadingsWithTheirIndicesAndDecimates) {
  Revolution rev;
  for (int i = 0; i < 360; ++i) rev.readings[static_cast<std::size_t>(i)].range = 1.0;
  rev.readings[3].range = 0.0;   // no return
  rev.readings[6].range = 0.05;  // below the LDS-01's range
  rev.readings[9].range = 3.6;   // beyond it
  rev.readings[12].range = 3.5;  // at the limit: valid
  const ScanPointsConfig off{.undistort = false};
  const ScanPoints all = scan_points(rev, kWafflePi, OdometryHistory{}, rev.end_time(), off);
  EXPECT_EQ(all.points.size(), 357u);
  EXPECT_TRUE(std::none_of(all.points.begin(), all.points.end(), [](const auto& p) {
    return p.index == 3 || p.index == 6 || p.index == 9;
  }));

  ScanPointsConfig every_third = off;
  every_third.decimation = 3;
  const ScanPoints third =
      scan_points(rev, kWafflePi, OdometryHistory{}, rev.end_time(), every_third);
  EXPECT_EQ(third.points.size(), 120u - 3u);
  for (const auto& p : third.points) EXPECT_EQ(p.index % 3, 0);
  EXPECT_EQ(third.points[1].index, 12);
}

//! The robot drives an arc (v, w) and is at `end` when the revolution ends.
Trajectory arc_ending_at(const Pose2& end, double end_time, double v, double w) {
  return [=](double t) {
    const double tau = t - end_time;
    const double a = w * tau;
    const Pose2 local = std::abs(w) < 1e-12
                            ? Pose2{v * tau, 0, 0}
                            : Pose2{v / w * std::sin(a), v / w * (1 - std::cos(a)), a};
    return duo::localizer::compose(end, local);
  };
}

TEST(ScanPoints, UndistortionPutsTheReadingsOfATurningRobotBackOnTheWalls) {
  const auto scenario =
      duo::core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/lab-8.yaml");
  const duo::core::DistanceField field(scenario.grid);
  std::mt19937 rng{3};
  const Pose2 end{1.2, 1.6, 1.5};  // facing the north wall, 1.9 m off: reading 359 returns
  Revolution probe;
  probe.start_time = 10.0;
  const auto truth = arc_ending_at(end, probe.end_time(), 0.2, 1.0);  // 1 rad/s: 0.2 rad a turn
  ScanOptions noiseless;
  noiseless.noise = 0.0;
  const Revolution rev = synthetic_revolution(scenario.grid, truth, 10.0, noiseless, rng);
  const auto odometry = odometry_of(truth, 9.5, 10.3);

  const auto worst_wall_distance = [&](const ScanPoints& s) {
    double worst = 0;
    for (const auto& p : s.points)
      worst = std::max(worst, std::abs(field.distance(duo::localizer::transform(end, p.position))));
    return worst;
  };
  const ScanPoints undistorted = scan_points(rev, kWafflePi, odometry, rev.end_time());
  const ScanPoints raw =
      scan_points(rev, kWafflePi, odometry, rev.end_time(), ScanPointsConfig{.undistort = false});
  ASSERT_GT(undistorted.points.size(), 250u);
  EXPECT_EQ(undistorted.uncovered, 0);
  EXPECT_TRUE(undistorted.reference_covered);
  EXPECT_LT(worst_wall_distance(undistorted), 0.002);
  EXPECT_GT(worst_wall_distance(raw), 0.10);
  // The last reading is at the reference instant: undistortion leaves it alone.
  EXPECT_EQ(undistorted.points.back().index, 359);
  expect_near(undistorted.points.back().position, raw.points.back().position, 1e-9);
}

TEST(ScanPoints, SaysWhatTheOdometryDoesNotCover) {
  Revolution rev;
  rev.start_time = 20.0;
  for (auto& r : rev.readings) r.range = 1.0;
  // Turning at 1 rad/s, odometry known only from the revolution's middle on.
  const auto truth = [](double t) { return Pose2{0, 0, t - 20.0}; };
  OdometryHistory half(4.0, 0.05);
  for (double t = 20.1; t <= 20.2 + 1e-9; t += 0.01) half.add({t, truth(t)});
  const ScanPoints s = scan_points(rev, kWafflePi, half, rev.end_time());
  const int before_middle =
      static_cast<int>(std::count_if(s.points.begin(), s.points.end(), [&](const auto& p) {
        return rev.reading_time(p.index) < 20.1;
      }));
  EXPECT_EQ(before_middle, 180);
  EXPECT_EQ(s.uncovered, before_middle);
  EXPECT_TRUE(s.reference_covered);
  // An uncovered reading gets the motion from the oldest covered instant: reading 0 turns back
  // by the 0.1 rad - 0.2 * 359/360 between it and the reference, not by its own 0.2.
  const double turn = 0.1 - 0.2 * 359.0 / 360.0;
  const Vec2 seen(1.0 - 0.064, 0.0);
  expect_near(s.points[0].position, Vec2(std::cos(turn) * seen.x(), std::sin(turn) * seen.x()),
              1e-9);

  // No odometry at all: the points as seen, every one counted.
  const ScanPoints none = scan_points(rev, kWafflePi, OdometryHistory{}, rev.end_time());
  EXPECT_EQ(none.uncovered, 360);
  EXPECT_FALSE(none.reference_covered);
  expect_near(none.points[0].position, seen);

  // A reference beyond the odometry: the newest sample stands in for it.
  OdometryHistory early(4.0, 0.05);
  for (double t = 19.9; t <= 20.05 + 1e-9; t += 0.01) early.add({t, truth(t)});
  const ScanPoints late = scan_points(rev, kWafflePi, early, rev.end_time());
  EXPECT_FALSE(late.reference_covered);
  EXPECT_GT(late.uncovered, 0);
}

TEST(ScanPoints, DropsThePointsOnTheOtherRobot) {
  ScanPoints s;
  s.points = {{Vec2(1.0, 0.0), 0}, {Vec2(0.0, 1.0), 90}, {Vec2(0.0, 1.3), 91}, {Vec2(-1, 0), 180}};
  // The robot at (2, 0) facing +y: base (0, 1) is map (1, 0); the other robot there, 0.21 m.
  const Pose2 guess{2.0, 0.0, kPi / 2};
  EXPECT_EQ(duo::localizer::drop_points_near(s, guess, Vec2(1.0, 0.0), 0.21, 0.05), 1);
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[1].index, 91);  // 0.3 m from its centre: beyond 0.26
  EXPECT_EQ(duo::localizer::drop_points_near(s, guess, Vec2(1.0, 0.0), 0.21, 0.1), 1);
  EXPECT_EQ(s.points.size(), 2u);
}

}  // namespace
