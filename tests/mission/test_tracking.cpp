// The tracking error from published poses: each pose against the plan's reference at the same
// instant, and the driven paths resampled for the map plot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "duo/mission/error_plot.hpp"
#include "duo/mission/tracking.hpp"

namespace duo::mission {
namespace {

const core::Trajectory kLine = {{0, 0, 0, 0}, {10, 1, 0, 0}};  // 0.1 m/s along x

TEST(Tracking, TheReferenceIsLinearAndHeldAtTheEnds) {
  EXPECT_NEAR(reference_position(kLine, 5).x(), 0.5, 1e-12);
  EXPECT_NEAR(reference_position(kLine, -1).x(), 0.0, 1e-12);
  EXPECT_NEAR(reference_position(kLine, 12).x(), 1.0, 1e-12);
}

TEST(Tracking, ReferenceInterpolatesBetweenPointsAndHoldsTheEnds) {
  core::Trajectory t;  // 0.1 m per second along y = 2, 11 points
  for (int i = 0; i <= 10; ++i) t.push_back({1.0 * i, 0.1 * i, 2.0, 0.0});
  EXPECT_NEAR(reference_position(t, 2.5).x(), 0.25, 1e-12);
  EXPECT_NEAR(reference_position(t, 2.5).y(), 2.0, 1e-12);
  EXPECT_NEAR(reference_position(t, -3.0).x(), 0.0, 1e-12);  // waiting: the start pose
  EXPECT_NEAR(reference_position(t, 99.0).x(), 1.0, 1e-12);  // holding: the goal
  EXPECT_NEAR(reference_position(t, 10.0).x(), 1.0, 1e-12);
}

TEST(Tracking, EachPoseIsComparedAtItsOwnStamp) {
  const double start = 1000;
  std::vector<PoseSample> poses;
  // On the reference, except 3 cm to the side at t = 4 s; and one pose before the start.
  poses.push_back({start - 1, 0, 0, 0});
  for (int i = 0; i <= 10; ++i) poses.push_back({start + i, 0.1 * i, i == 4 ? 0.03 : 0.0, 0});
  const RobotTrack t = track(poses, kLine, start, 10);
  ASSERT_EQ(t.errors.size(), 11u);
  EXPECT_NEAR(t.summary.max_m, 0.03, 1e-12);
  EXPECT_NEAR(t.summary.rms_m, 0.03 / std::sqrt(11.0), 1e-12);
  EXPECT_NEAR(t.errors[4].t, 4.0, 1e-12);
  // A mission that ended at 5 s counts only its poses.
  EXPECT_EQ(track(poses, kLine, start, 5).errors.size(), 6u);
}

TEST(Tracking, DrivenPathsShareOneTimeGrid) {
  const double start = 50;
  std::vector<PoseSample> left, right;
  for (int i = 0; i <= 100; ++i) left.push_back({start + 0.1 * i, 0.01 * i, 0, 0});
  for (int i = 0; i <= 33; ++i) right.push_back({start + 0.3 * i, 0.03 * i, 1, 0});
  core::Plan plan;
  plan.left = kLine;
  plan.right = {{0, 0, 1, 0}, {10, 1, 1, 0}};
  const auto driven = driven_plan(plan, track(left, plan.left, start, 10),
                                  track(right, plan.right, start, 10), 0.5);
  ASSERT_EQ(driven.left.size(), driven.right.size());
  ASSERT_GE(driven.left.size(), 19u);
  EXPECT_NEAR(driven.right[3].x, 0.15, 1e-9);  // interpolated between the right's poses
  EXPECT_NEAR(driven.left[3].t, 1.5, 1e-9);
}

TEST(Tracking, TheErrorPlotIsWritten) {
  const auto file = std::filesystem::temp_directory_path() / "duo_tracking_error_test.png";
  std::filesystem::remove(file);
  std::vector<PoseSample> poses;
  for (int i = 0; i <= 10; ++i) poses.push_back({100.0 + i, 0.1 * i, 0.01 * (i % 3), 0});
  const auto t = track(poses, kLine, 100, 10);
  plot_tracking_error(t, t, file, "test");
  EXPECT_GT(std::filesystem::file_size(file), 1000u);
  EXPECT_THROW(plot_tracking_error(t, t, "/no/such/dir/x.png", "test"), std::runtime_error);
}

}  // namespace
}  // namespace duo::mission
