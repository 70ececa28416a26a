// When a plan's points are driven (mission/pacing.hpp): the plan's clock, slowed where the
// wheels cannot keep it, one clock for both robots.
#include <gtest/gtest.h>

#include <cmath>

#include "duo/mission/pacing.hpp"

namespace duo::mission {
namespace {

// Both robots side by side, `n` points every 0.2 s, each step `step` m ahead and `turn` rad.
core::Plan side_by_side(int n, double step, double turn) {
  core::Plan p;
  p.step_time = 0.2;
  for (int i = 0; i < n; ++i) {
    p.left.push_back({0.2 * i, step * i, 1.0, turn * i});
    p.right.push_back({0.2 * i, step * i, 0.0, turn * i});
  }
  return p;
}

std::vector<double> steps(const core::Trajectory& t) {
  std::vector<double> dt;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) dt.push_back(t[k + 1].t - t[k].t);
  return dt;
}

constexpr double kR = 0.287 / 2;

TEST(Pacing, AStepTooFastForTheWheelsTakesWhatTheFasterWheelNeeds) {
  // 0.05 m and 0.1 rad per 0.2 s: the outer rim at (0.05 + R 0.1) / 0.2 = 0.32 m/s.
  const PacingLimits limits;
  const PacedPlan paced = pace(side_by_side(60, 0.05, 0.1), limits);
  const auto dt = steps(paced.plan.left);
  for (std::size_t k = 20; k < 40; ++k) {
    EXPECT_NEAR(dt[k], (0.05 + kR * 0.1) / limits.wheel_speed, 1e-9) << k;
  }
  EXPECT_EQ(paced.slowed_steps, 59);
  EXPECT_NEAR(paced.planned_s, 59 * 0.2, 1e-9);
  EXPECT_NEAR(paced.paced_s, paced.plan.left.back().t, 1e-12);
  EXPECT_GT(paced.paced_s, 59 * (0.05 + kR * 0.1) / limits.wheel_speed);
}

TEST(Pacing, ASlowPlanKeepsItsClockBetweenTheRampsFromAndToRest) {
  // 0.02 m per 0.2 s, no turn: 0.1 m/s, within the wheels; only the start and the end ramp.
  const PacingLimits limits;
  const PacedPlan paced = pace(side_by_side(50, 0.02, 0.0), limits);
  const auto dt = steps(paced.plan.left);
  // From rest at 0.3 m/s^2 the rim reaches sqrt(2 0.3 0.02) = 0.11 m/s over the first step,
  // half that on average; from the second step on it could go faster than the plan's 0.1.
  EXPECT_NEAR(dt.front(), 0.02 / (0.5 * std::sqrt(2 * 0.3 * 0.02)), 1e-9);
  EXPECT_NEAR(dt.back(), dt.front(), 1e-9);
  for (std::size_t k = 1; k + 1 < dt.size(); ++k) EXPECT_NEAR(dt[k], 0.2, 1e-12) << k;
  EXPECT_EQ(paced.slowed_steps, 2);
}

TEST(Pacing, TheRimSpeedChangesAtMostByTheAcceleration) {
  // From rest into steps the wheels could take at 0.25 m/s: a ramp, at 0.3 m/s^2.
  PacingLimits limits;
  limits.wheel_speed = 0.25;
  const PacedPlan paced = pace(side_by_side(40, 0.05, 0.0), limits);
  const auto dt = steps(paced.plan.left);
  double v = 0;  // the rim speed at the point the step starts from
  for (std::size_t k = 0; k < 10; ++k) {
    const double next = 2 * 0.05 / dt[k] - v;  // a step's mean speed is (v + next) / 2
    EXPECT_LE(next * next - v * v, 2 * limits.wheel_acceleration * 0.05 + 1e-9) << k;
    EXPECT_LE(next, limits.wheel_speed + 1e-9) << k;
    v = next;
  }
  EXPECT_NEAR(v, 0.25, 1e-9);  // reached within 0.25^2 / 0.6 = 10 cm: two steps
}

TEST(Pacing, BothRobotsKeepOneClockAndThePlansPoints) {
  core::Plan plan = side_by_side(30, 0.03, 0.0);
  for (std::size_t i = 10; i < 20; ++i) plan.right[i].phi = 0.1 * static_cast<double>(i - 10);
  for (std::size_t i = 20; i < 30; ++i) plan.right[i].phi = 1.0;
  const PacedPlan paced = pace(plan, {});
  ASSERT_EQ(paced.plan.left.size(), plan.left.size());
  for (std::size_t i = 0; i < plan.left.size(); ++i) {
    EXPECT_EQ(paced.plan.left[i].t, paced.plan.right[i].t) << i;
    EXPECT_EQ(paced.plan.left[i].x, plan.left[i].x);
    EXPECT_EQ(paced.plan.right[i].phi, plan.right[i].phi);
  }
  // The right robot's turn (0.03 m and 0.1 rad per step: 0.22 m/s) slows both.
  const auto dt = steps(paced.plan.left);
  EXPECT_NEAR(dt[15], (0.03 + kR * 0.1) / 0.21, 1e-9);
  EXPECT_NEAR(dt[5], 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(paced.plan.step_time, 0.2);
}

TEST(Pacing, StandingStepsKeepThePlansTimeAndDegeneratePlansStayAsTheyAre) {
  core::Plan plan = side_by_side(5, 0.0, 0.0);
  const PacedPlan standing = pace(plan, {});
  for (std::size_t i = 0; i < plan.left.size(); ++i) {
    EXPECT_DOUBLE_EQ(standing.plan.left[i].t, plan.left[i].t);
  }
  EXPECT_EQ(standing.slowed_steps, 0);
  core::Plan one = side_by_side(1, 0.05, 0.0);
  EXPECT_EQ(pace(one, {}).plan.left, one.left);
  core::Plan uneven = side_by_side(4, 0.05, 0.0);
  uneven.right.pop_back();
  EXPECT_EQ(pace(uneven, {}).plan.left, uneven.left);
  // One step from rest to rest: a triangle at the acceleration.
  const PacedPlan single = pace(side_by_side(2, 0.05, 0.0), {});
  EXPECT_NEAR(single.paced_s, 2 * std::sqrt(0.05 / 0.3), 1e-9);
}

}  // namespace
}  // namespace duo::mission
