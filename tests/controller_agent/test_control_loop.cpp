// The agent's loop timing on a simulated clock (no DDS, no threads, no sleeps): a cycle per
// fresh pose, a fallback a period (1.25 right after a pose) without one, the period
// statistics and overruns, and the status cadence.
#include <gtest/gtest.h>

#include <chrono>

#include "duo/controller/control_loop.hpp"

namespace duo::controller {
namespace {

using Clock = ControlLoop::Clock;
using std::chrono::microseconds;
using std::chrono::milliseconds;

constexpr double kWall0 = 1.8e9;

class ControllerLoopTest : public ::testing::Test {
 protected:
  static AgentConfig config() {
    AgentConfig c;
    c.robot = "left";
    c.controller.require_partner = false;
    return c;  // 100 Hz loop, 10 Hz status
  }
  Clock::time_point at(double ms) const {
    return t0_ + std::chrono::duration_cast<Clock::duration>(
                     std::chrono::duration<double, std::milli>(ms));
  }
  double since_start_ms(Clock::time_point t) const {
    return std::chrono::duration<double, std::milli>(t - t0_).count();
  }
  LoopCycle step(ControlLoop& loop, double ms) { return loop.step(at(ms), kWall0 + ms / 1e3); }
  void pose(ControlLoop& loop, double ms) {
    loop.on_pose(Vec3::Zero(), kWall0 + ms / 1e3, at(ms));
    loop.on_velocity(Vec2::Zero(), at(ms));
  }

  Clock::time_point t0_{Clock::now()};
};

TEST_F(ControllerLoopTest, FirstFallbackIsAPeriodAfterTheStart) {
  ControlLoop loop(config(), {}, at(0));
  EXPECT_DOUBLE_EQ(since_start_ms(loop.deadline()), 10.0);
}

TEST_F(ControllerLoopTest, AFreshPoseRunsACycleAndWaitsAQuarterPeriodLongerForTheNext) {
  ControlLoop loop(config(), {}, at(0));
  pose(loop, 3.0);
  const LoopCycle c = step(loop, 3.0);
  EXPECT_TRUE(c.fresh_pose);
  EXPECT_DOUBLE_EQ(since_start_ms(loop.deadline()), 3.0 + 12.5);
  // No pose by the deadline: a fallback cycle on the extrapolated pose, then every period.
  const LoopCycle fallback = step(loop, 15.5);
  EXPECT_FALSE(fallback.fresh_pose);
  EXPECT_DOUBLE_EQ(since_start_ms(loop.deadline()), 25.5);
  EXPECT_EQ(fallback.seq, c.seq + 1);
}

TEST_F(ControllerLoopTest, RecordsTheIntervalsBetweenCyclesAndCountsOverruns) {
  ControlLoop loop(config(), {}, at(0));
  for (int k = 0; k <= 100; ++k) {
    pose(loop, 10.0 * k);
    step(loop, 10.0 * k);
  }
  auto stats = loop.stats();
  EXPECT_EQ(stats.cycles, 100u);  // intervals, not cycles: the first has no predecessor
  EXPECT_NEAR(stats.period_p50, 0.010, 1e-9);
  EXPECT_NEAR(stats.rate_hz, 100.0, 1e-6);
  EXPECT_EQ(stats.overruns, 0u);
  step(loop, 1000.0 + 20.0);  // two periods exactly: late, not an overrun
  step(loop, 1020.0 + 25.0);  // longer than two periods: an overrun
  stats = loop.stats();
  EXPECT_EQ(stats.overruns, 1u);
  EXPECT_NEAR(stats.period_max, 0.025, 1e-9);
}

TEST_F(ControllerLoopTest, StatusIsDueWithTheFirstCycleThenEveryStatusPeriod) {
  ControlLoop loop(config(), {}, at(0));
  int due = 0;
  double first_due = -1;
  for (int k = 1; k <= 100; ++k) {  // one second at 100 Hz
    if (step(loop, 10.0 * k).status) {
      if (first_due < 0) first_due = 10.0 * k;
      ++due;
    }
  }
  EXPECT_EQ(first_due, 10.0);
  EXPECT_EQ(due, 10);
}

TEST_F(ControllerLoopTest, StopsWhenThePoseGoesStaleOnFallbackCycles) {
  // The safety check runs on the loop's own cycles: with no pose the fallback keeps cycling
  // and the agent stops on `stale pose` within the timeout and a period.
  ControlLoop loop(config(), {}, at(0));
  AgentPlan plan;
  plan.plan_id = 3;
  plan.left_robot = "left";
  plan.right_robot = "right";
  plan.start_time = kWall0 + 0.05;
  for (int i = 0; i <= 10; ++i) {
    plan.left.push_back({0.2 * i, 0.0, 0.0, 0.0});
    plan.right.push_back({0.2 * i, 0.0, 1.0, 0.0});
  }
  ASSERT_TRUE(loop.offer_plan(plan, kWall0, at(0)).decision.accepted);
  double ms = 0;
  for (; ms <= 500; ms += 10) {
    pose(loop, ms);
    step(loop, ms);
  }
  ASSERT_EQ(loop.status().state, AgentState::kTracking) << loop.status().reason;
  const double last_pose = ms - 10;
  double stopped_at = -1;
  for (; ms <= 1000 && stopped_at < 0; ms += 10) {
    loop.on_velocity(Vec2::Zero(), at(ms));
    const LoopCycle c = step(loop, ms);
    if (loop.status().state == AgentState::kStopped) {
      stopped_at = ms;
      EXPECT_FALSE(c.output.from_pose);
      EXPECT_EQ(c.output.torque.left, 0.0);
    }
  }
  EXPECT_GT(stopped_at - last_pose, 100.0 - 1e-9);
  EXPECT_LE(stopped_at - last_pose, 110.0 + 1e-9);
  EXPECT_NE(loop.status().reason.find("stale pose"), std::string::npos) << loop.status().reason;
}

TEST_F(ControllerLoopTest, WaitAndStepReturnsNothingOnceStopped) {
  ControlLoop loop(config(), {}, at(0));
  loop.stop();
  EXPECT_FALSE(loop.wait_and_step([] { return kWall0; }));
}

TEST_F(ControllerLoopTest, ARefusedPlanComesWithTheStatusToPublish) {
  ControlLoop loop(config(), {}, at(0));
  AgentPlan plan;
  plan.left_robot = "alpha";
  plan.right_robot = "beta";
  const PlanOffer offer = loop.offer_plan(plan, kWall0, at(0));
  EXPECT_FALSE(offer.decision.accepted);
  ASSERT_TRUE(offer.refusal_status);
  EXPECT_EQ(offer.refusal_status->reason, offer.decision.reason);
}

}  // namespace
}  // namespace duo::controller
