// The start handshake between the two agents (issue 13, "One robot must never drive alone"),
// on a simulated clock: each agent's status is handed to the other as DDS would, or withheld
// as a lost or late sample is. Every split (one refuses, one never receives, one receives late,
// one's acceptance arrives late, one moves on) must end with neither robot driving alone.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "duo/controller/agent.hpp"

namespace duo::controller {
namespace {

using Clock = Agent::Clock;

constexpr double kWall0 = 1.8e9;  // a wall clock in 2027
constexpr double kStart = 0.505;  // the plan's start [s after kWall0], between two cycles
constexpr double kCycle = 0.01;   // 100 Hz

bool drives(const AgentOutput& out) { return out.torque.left != 0.0 || out.torque.right != 0.0; }

AgentConfig config(const std::string& robot) {
  AgentConfig c;
  c.robot = robot;
  return c;
}

class ControllerStartHandshakeTest : public ::testing::Test {
 protected:
  Clock::time_point at(double t) const {
    return t0_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t));
  }
  //! A 2 s straight run, the right robot 0.6 m beside the left, starting at kStart.
  static AgentPlan plan(std::uint32_t id = 7, double start = kStart) {
    AgentPlan p;
    p.plan_id = id;
    p.left_robot = "left";
    p.right_robot = "right";
    p.start_time = kWall0 + start;
    for (int i = 0; i <= 10; ++i) {
      const double s = 0.1 * i;
      p.left.push_back({0.2 * i, 0.3 * s * s * (3 - 2 * s), 0.0, 0.0});
      p.right.push_back({0.2 * i, p.left.back().x, 0.6, 0.0});
    }
    return p;
  }
  bool offer(Agent& a, const AgentPlan& p, double t) {
    return a.offer_plan(p, kWall0 + t, at(t)).accepted;
  }
  static PartnerReport report_of(const Agent& a) {
    return {a.status().state, a.status().plan_id, a.status().reason};
  }
  //! One cycle of both agents at t: fresh poses and odometry at their plan's start, then each
  //! status delivered to the other unless withheld. Records whether each drove.
  void cycle(double t, bool to_left = true, bool to_right = true) {
    for (Agent* a : {&left_, &right_}) {
      const double y = a == &left_ ? 0.0 : 0.6;
      a->on_pose({0.0, y, 0.0}, kWall0 + t, at(t));
      a->on_velocity(Vec2::Zero(), at(t));
    }
    left_drove_ = drives(left_.step(at(t), kWall0 + t)) || left_drove_;
    right_drove_ = drives(right_.step(at(t), kWall0 + t)) || right_drove_;
    if (to_left) left_.on_partner_status(report_of(right_), at(t));
    if (to_right) right_.on_partner_status(report_of(left_), at(t));
  }
  //! Cycles every kCycle from `from`, up to (not including) `to`.
  void run(double from, double to, bool to_left = true, bool to_right = true) {
    for (double t = from; t < to - 1e-6; t += kCycle) cycle(t, to_left, to_right);
  }
  std::string why() const {
    return "left: " + std::string(to_string(left_.status().state)) + " (" + left_.status().reason +
           "); right: " + to_string(right_.status().state) + " (" + right_.status().reason + ")";
  }

  Clock::time_point t0_{Clock::now()};
  Agent left_{config("left")};
  Agent right_{config("right")};
  bool left_drove_{false}, right_drove_{false};
};

TEST_F(ControllerStartHandshakeTest, BothStartTogetherWhenBothAcceptedTheSamePlan) {
  run(0.0, 0.1);
  ASSERT_TRUE(offer(left_, plan(), 0.1));
  ASSERT_TRUE(offer(right_, plan(), 0.1));
  run(0.1, 0.51);
  EXPECT_FALSE(left_drove_ || right_drove_);
  cycle(0.51);  // the first cycle after the start
  EXPECT_EQ(left_.status().state, AgentState::kTracking) << why();
  EXPECT_EQ(right_.status().state, AgentState::kTracking) << why();
  run(0.52, 1.5);
  EXPECT_EQ(left_.status().state, AgentState::kTracking) << why();
  EXPECT_EQ(right_.status().state, AgentState::kTracking) << why();
  EXPECT_TRUE(left_drove_ && right_drove_);
}

TEST_F(ControllerStartHandshakeTest, APlanOneAgentRefusesStartsNeither) {
  run(0.0, 0.1);
  AgentPlan bad = plan();
  bad.right[4].y = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(offer(left_, bad, 0.1));
  ASSERT_FALSE(offer(right_, bad, 0.1));
  run(0.1, 1.5);
  EXPECT_FALSE(left_drove_ || right_drove_) << why();
  EXPECT_EQ(left_.status().state, AgentState::kStopped) << why();
  EXPECT_EQ(left_.status().reason.rfind("plan 7 not started: partner right has not accepted it", 0),
            0u)
      << why();
  // The partner's own refusal is in our reason, so the operator sees why at one glance.
  EXPECT_NE(left_.status().reason.find("plan 7 refused"), std::string::npos) << why();
  EXPECT_EQ(right_.status().state, AgentState::kIdle) << why();
}

TEST_F(ControllerStartHandshakeTest, APartnerThatNeverReceivedThePlanStartsNeither) {
  run(0.0, 0.1);
  ASSERT_TRUE(offer(left_, plan(), 0.1));
  run(0.1, 1.5);
  EXPECT_FALSE(left_drove_ || right_drove_) << why();
  EXPECT_EQ(left_.status().state, AgentState::kStopped) << why();
  EXPECT_NE(left_.status().reason.find("it is idle on plan 0"), std::string::npos) << why();
  EXPECT_EQ(right_.status().state, AgentState::kIdle) << why();
}

TEST_F(ControllerStartHandshakeTest, APlanReceivedAfterItsStartStartsNeither) {
  run(0.0, 0.1);
  ASSERT_TRUE(offer(left_, plan(), 0.1));
  run(0.1, 0.55);
  EXPECT_FALSE(offer(right_, plan(), 0.55));  // its start is in the past
  run(0.55, 1.5);
  EXPECT_FALSE(left_drove_ || right_drove_) << why();
  EXPECT_EQ(left_.status().state, AgentState::kStopped) << why();
  EXPECT_NE(right_.status().reason.find("past"), std::string::npos) << why();
}

// The right agent accepts in time, but its status does not reach the left before the start
// (lost or late): the left refuses the start; the right, which saw the left waiting, starts and
// stops one status later. Neither drives on: the stop of one stops both.
TEST_F(ControllerStartHandshakeTest, AnAcceptanceHeardTooLateStopsBoth) {
  run(0.0, 0.1);
  ASSERT_TRUE(offer(left_, plan(), 0.1));
  run(0.1, 0.45);
  ASSERT_TRUE(offer(right_, plan(), 0.45));
  run(0.45, 0.52, /*to_left=*/false);  // the start (0.505) is in here
  EXPECT_EQ(left_.status().state, AgentState::kStopped) << why();
  EXPECT_FALSE(left_drove_);
  run(0.52, 1.5);
  EXPECT_EQ(right_.status().state, AgentState::kStopped) << why();
  EXPECT_NE(right_.status().reason.find("partner left stopped: plan 7 not started"),
            std::string::npos)
      << why();
  EXPECT_FALSE(left_drove_);
}

TEST_F(ControllerStartHandshakeTest, APartnerThatMovesToAnotherPlanStopsUs) {
  run(0.0, 0.1);
  ASSERT_TRUE(offer(left_, plan(), 0.1));
  ASSERT_TRUE(offer(right_, plan(), 0.1));
  run(0.1, 1.0);
  ASSERT_EQ(left_.status().state, AgentState::kTracking) << why();
  ASSERT_TRUE(offer(right_, plan(8, 3.0), 1.0));  // only the right gets the new plan
  run(1.0, 1.1);
  EXPECT_EQ(left_.status().state, AgentState::kStopped) << why();
  EXPECT_EQ(left_.status().reason, "partner right is waiting on plan 8, not on plan 7") << why();
  // ... and the new plan starts for neither, since the left never accepted it.
  run(1.1, 3.1);
  EXPECT_NE(right_.status().state, AgentState::kTracking) << why();
}

TEST_F(ControllerStartHandshakeTest, APartnerStillWaitingAfterTheStartStopsUs) {
  run(0.0, 0.1);
  ASSERT_TRUE(offer(left_, plan(), 0.1));
  ASSERT_TRUE(offer(right_, plan(), 0.1));
  run(0.1, 0.52);
  ASSERT_EQ(left_.status().state, AgentState::kTracking) << why();
  // From now the left hears a right that stays `waiting` (its clock far behind ours).
  const PartnerReport waiting{AgentState::kWaiting, 7, "plan 7 starts in 0.4 s"};
  double t = 0.52;
  for (; t < kStart + 0.5 && left_.status().state == AgentState::kTracking; t += kCycle) {
    left_.on_pose(Vec3::Zero(), kWall0 + t, at(t));
    left_.on_velocity(Vec2::Zero(), at(t));
    left_.on_partner_status(waiting, at(t));
    left_.step(at(t), kWall0 + t);
  }
  EXPECT_EQ(left_.status().state, AgentState::kStopped) << why();
  EXPECT_EQ(left_.status().reason, "partner right has not started plan 7");
  // Tolerated for one partner timeout (a status period and a clock offset), not longer.
  EXPECT_NEAR(t - kStart, left_.config().safety.partner_timeout, 3 * kCycle);
}

// An operator's stop and clear: both re-arm. A partner whose clear was lost stays stopped,
// its reason an echo of the stop; past a status period that is a partner not driving beside
// us, and it stops us.
TEST_F(ControllerStartHandshakeTest, APartnerStillStoppedAfterAClearStopsUs) {
  run(0.0, 0.1);
  ASSERT_TRUE(offer(left_, plan(), 0.1));
  ASSERT_TRUE(offer(right_, plan(), 0.1));
  run(0.1, 0.8);
  left_.on_stop(true, "operator", "check the net", at(0.8));
  right_.on_stop(true, "operator", "check the net", at(0.8));
  run(0.8, 0.9);
  left_.on_stop(false, "operator", "", at(0.9));
  right_.on_stop(false, "operator", "", at(0.9));
  run(0.9, 1.0);
  EXPECT_EQ(left_.status().state, AgentState::kTracking) << why();
  EXPECT_EQ(right_.status().state, AgentState::kTracking) << why();
  right_.on_stop(true, "operator", "check the net", at(1.0));
  left_.on_stop(true, "operator", "check the net", at(1.0));
  run(1.0, 1.1);
  left_.on_stop(false, "operator", "", at(1.1));  // the right's clear is lost
  run(1.1, 1.2);
  EXPECT_EQ(left_.status().state, AgentState::kTracking) << why();  // an echo, at first
  run(1.2, 1.5);
  EXPECT_EQ(left_.status().state, AgentState::kStopped) << why();
  EXPECT_EQ(left_.status().reason, "partner right stopped: stop from operator: check the net");
}

}  // namespace
}  // namespace duo::controller
