// The agent's plan handling and safety behaviour, on simulated clocks (no DDS, no sleeps).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "duo/controller/agent.hpp"
#include "duo/controller/plant.hpp"
#include "support/closed_loop.hpp"
#include "support/figure_eight.hpp"

namespace duo::controller {
namespace {

using Clock = Agent::Clock;
using std::chrono::milliseconds;

constexpr double kWall0 = 1.8e9;  // a wall clock in 2027

class ControllerAgentTest : public ::testing::Test {
 protected:
  AgentConfig config(ControllerKind kind = ControllerKind::kMrac) {
    AgentConfig c;
    c.robot = "left";
    c.controller.kind = kind;
    return c;
  }
  Clock::time_point at(double t) const {
    return t0_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t));
  }
  AgentPlan straight_plan(double start_in = 1.0, std::uint32_t id = 7) const {
    AgentPlan p;
    p.plan_id = id;
    p.left_robot = "left";
    p.right_robot = "right";
    p.start_time = kWall0 + start_in;
    for (int i = 0; i <= 10; ++i) {
      p.left.push_back({0.2 * i, 0.04 * i, 0.0, 0.0});
      p.right.push_back({0.2 * i, 0.04 * i, 1.0, 0.0});
    }
    return p;
  }
  //! Feeds fresh inputs (pose at the plan's start, at rest) and the partner's status at t.
  void feed(Agent& a, double t, const Vec3& q = Vec3::Zero(), const Vec2& v = Vec2::Zero(),
            AgentState partner_state = AgentState::kTracking) {
    a.on_pose(q, kWall0 + t, at(t));
    a.on_velocity(v, at(t));
    partner(a, t, partner_state);
  }
  //! The partner's status at t: on our plan (as a partner in step is), unless `plan` says.
  void partner(Agent& a, double t, AgentState state, const std::string& reason = "",
               std::optional<std::uint32_t> plan = std::nullopt) {
    a.on_partner_status({state, plan.value_or(a.status().plan_id), reason}, at(t));
  }
  AgentOutput step(Agent& a, double t) { return a.step(at(t), kWall0 + t); }
  //! Plan 7 offered at 0, starting at 0.01 s; inputs fed and one step taken at 0.02 s.
  void start_plan(Agent& a) {
    ASSERT_TRUE(a.offer_plan(straight_plan(0.01), kWall0, at(0)).accepted);
    feed(a, 0.02);
    step(a, 0.02);
  }

  Clock::time_point t0_{Clock::now()};
};

TEST_F(ControllerAgentTest, AcceptsItsPlanWaitsForTheStartThenTracks) {
  Agent a(config());
  EXPECT_EQ(a.status().state, AgentState::kIdle);
  const auto d = a.offer_plan(straight_plan(1.0), kWall0, at(0));
  EXPECT_TRUE(d.accepted) << d.reason;
  feed(a, 0.5);
  EXPECT_FALSE(step(a, 0.5).from_pose);
  EXPECT_EQ(a.status().state, AgentState::kWaiting);
  EXPECT_NEAR(a.status().plan_time, -0.5, 1e-9);
  feed(a, 1.01);
  const auto out = step(a, 1.01);
  EXPECT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
  EXPECT_TRUE(out.from_pose);
  EXPECT_NEAR(out.pose_stamp, kWall0 + 1.01, 1e-6);
}

TEST_F(ControllerAgentTest, RefusesAPlanForAnotherRobotSet) {
  Agent a(config());
  AgentPlan p = straight_plan();
  p.right_robot = "charlie";
  const auto d = a.offer_plan(p, kWall0, at(0));
  EXPECT_FALSE(d.accepted);
  EXPECT_NE(d.reason.find("charlie"), std::string::npos) << d.reason;
  EXPECT_EQ(a.status().state, AgentState::kIdle);
  EXPECT_NE(a.status().reason.find("refused"), std::string::npos);
}

TEST_F(ControllerAgentTest, RunsTheRightTrajectoryWhenNamedRight) {
  AgentConfig c = config();
  c.robot = "right";
  Agent a(c);
  ASSERT_TRUE(a.offer_plan(straight_plan(0.1), kWall0, at(0)).accepted);
  feed(a, 0.2, {0.0, 1.0, 0.0});
  step(a, 0.2);
  EXPECT_EQ(a.status().state, AgentState::kTracking);
  EXPECT_LT(a.status().tracking_error, 0.05);  // on the right trajectory (y = 1), not the left
}

TEST_F(ControllerAgentTest, RefusesAPlanWhoseStartHasPassed) {
  Agent a(config());
  const auto d = a.offer_plan(straight_plan(-0.5), kWall0, at(0));
  EXPECT_FALSE(d.accepted);
  EXPECT_NE(d.reason.find("past"), std::string::npos) << d.reason;
}

TEST_F(ControllerAgentTest, RefusesAPlanStartingTooFarAhead) {
  Agent a(config());
  EXPECT_FALSE(a.offer_plan(straight_plan(3600.0), kWall0, at(0)).accepted);
}

TEST_F(ControllerAgentTest, RefusesMalformedTrajectories) {
  Agent a(config());
  AgentPlan p = straight_plan();
  p.right.pop_back();
  EXPECT_FALSE(a.offer_plan(p, kWall0, at(0)).accepted);
  p = straight_plan();
  p.left[3].t = p.left[2].t;
  const auto d = a.offer_plan(p, kWall0, at(0));
  EXPECT_FALSE(d.accepted);
  EXPECT_NE(d.reason.find("point 3"), std::string::npos) << d.reason;
}

TEST_F(ControllerAgentTest, StalePoseStopsWithZeroTorqueAndSaysWhy) {
  Agent a(config());
  ASSERT_TRUE(a.offer_plan(straight_plan(0.0 + 0.01), kWall0, at(0)).accepted);
  feed(a, 0.02);
  step(a, 0.02);
  ASSERT_EQ(a.status().state, AgentState::kTracking);
  // Velocity and partner stay fresh; the pose stops at 0.02.
  for (double t = 0.03; t < 0.12; t += 0.01) {
    a.on_velocity(Vec2::Zero(), at(t));
    partner(a, t, AgentState::kTracking);
    EXPECT_TRUE(step(a, t).from_pose) << t;
  }
  a.on_velocity(Vec2::Zero(), at(0.13));
  partner(a, 0.13, AgentState::kTracking);
  const auto out = step(a, 0.13);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_NE(a.status().reason.find("stale pose"), std::string::npos) << a.status().reason;
  EXPECT_FALSE(out.from_pose);
  EXPECT_EQ(out.torque.left, 0.0);
  EXPECT_EQ(out.torque.right, 0.0);
  // Fresh inputs alone do not restart it: it waits for a new plan or a clear.
  feed(a, 0.14);
  step(a, 0.14);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  a.on_stop(false, "operator", "", at(0.15));
  feed(a, 0.15);
  step(a, 0.15);
  EXPECT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
}

TEST_F(ControllerAgentTest, StaleVelocityStops) {
  Agent a(config());
  ASSERT_NO_FATAL_FAILURE(start_plan(a));
  a.on_pose(Vec3::Zero(), kWall0 + 0.2, at(0.2));
  partner(a, 0.2, AgentState::kTracking);
  step(a, 0.2);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_NE(a.status().reason.find("velocity"), std::string::npos) << a.status().reason;
}

TEST_F(ControllerAgentTest, StopMessageHoldsUntilClearedEvenAcrossANewPlan) {
  Agent a(config());
  ASSERT_NO_FATAL_FAILURE(start_plan(a));
  a.on_stop(true, "operator", "net snagged", at(0.03));
  feed(a, 0.03);
  const auto out = step(a, 0.03);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_EQ(a.status().reason, "stop from operator: net snagged");
  EXPECT_FALSE(out.from_pose);
  ASSERT_TRUE(a.offer_plan(straight_plan(1.0, 8), kWall0 + 0.04, at(0.04)).accepted);
  feed(a, 0.05);
  step(a, 0.05);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  a.on_stop(false, "operator", "", at(0.06));
  feed(a, 0.06);
  step(a, 0.06);
  EXPECT_EQ(a.status().state, AgentState::kWaiting) << a.status().reason;
  EXPECT_EQ(a.status().plan_id, 8u);
}

// A clear re-arms both agents, each deciding alone whether its robot is still on the plan.
// When ours resumes and the partner's declines, ours goes idle too: the duo cannot drive half
// a plan, and stopping would refuse the next mission until another release.
TEST_F(ControllerAgentTest, AReleaseThePartnerDidNotResumeLeavesUsIdleNotStopped) {
  for (const bool declined : {true, false}) {
    Agent a(config());
    ASSERT_NO_FATAL_FAILURE(start_plan(a));
    ASSERT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
    a.on_stop(true, "operator", "check the net", at(0.05));
    feed(a, 0.05, Vec3::Zero(), Vec2::Zero(), AgentState::kStopped);
    step(a, 0.05);
    a.on_stop(false, "operator", "carry on", at(0.06));
    feed(a, 0.06);
    partner(a, 0.06, AgentState::kStopped, "stop from operator: check the net");  // an echo
    step(a, 0.06);  // the robot is still on the plan: resumed
    ASSERT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
    partner(
        a, 0.07, AgentState::kIdle,
        declined ? "stop cleared; plan 7 not resumed: its reference is 0.233 m away" : "no plan");
    const AgentOutput out = step(a, 0.07);
    EXPECT_EQ(out.torque.left, 0.0);
    EXPECT_EQ(out.torque.right, 0.0);
    if (declined) {
      EXPECT_EQ(a.status().state, AgentState::kIdle) << a.status().reason;
      EXPECT_NE(a.status().reason.find("plan 7 not resumed: partner right did not resume it"),
                std::string::npos)
          << a.status().reason;
    } else {  // any other idle partner is not beside us: stopped, as before
      EXPECT_EQ(a.status().state, AgentState::kStopped) << a.status().reason;
    }
  }
}

// A latched stop may last minutes. Its release resumes a plan only where the robot still is
// on it; else the agent is idle (not stopped on a tracking error, which a mission's preflight
// would refuse), and the next plan runs.
TEST_F(ControllerAgentTest, AReleaseAfterALongStopLeavesTheAgentIdleAndTheNextPlanRuns) {
  Agent a(config());
  ASSERT_NO_FATAL_FAILURE(start_plan(a));
  ASSERT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
  a.on_stop(true, "operator", "check the net", at(0.05));
  for (double t = 0.05; t < 1.9; t += 0.05) {
    feed(a, t, Vec3::Zero(), Vec2::Zero(), AgentState::kStopped);  // the robot stays put
    step(a, t);
    ASSERT_EQ(a.status().state, AgentState::kStopped);
  }
  a.on_stop(false, "operator", "carry on", at(1.9));
  for (double t = 1.9; t < 2.0; t += 0.01) {
    feed(a, t);
    EXPECT_EQ(step(a, t).torque.left, 0.0);
  }
  EXPECT_EQ(a.status().state, AgentState::kIdle) << a.status().reason;
  // Re-armed at 1.9 s, plan time 1.89 s: the reference is at x = 0.2 m/s * 1.89 s + ...
  EXPECT_EQ(a.status().reason.rfind("stop cleared; plan 7 not resumed: its reference is 0.3", 0),
            0u)
      << a.status().reason;
  ASSERT_TRUE(a.offer_plan(straight_plan(2.5, 8), kWall0 + 2.0, at(2.0)).accepted);
  feed(a, 2.1);
  step(a, 2.1);
  EXPECT_EQ(a.status().state, AgentState::kWaiting) << a.status().reason;
  feed(a, 2.52);
  EXPECT_TRUE(step(a, 2.52).from_pose);
  EXPECT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
  EXPECT_EQ(a.status().plan_id, 8u);
}

TEST_F(ControllerAgentTest, PartnerSilenceStops) {
  Agent a(config());
  ASSERT_NO_FATAL_FAILURE(start_plan(a));
  for (double t = 0.03; t < 0.31; t += 0.01) {
    a.on_pose(Vec3::Zero(), kWall0 + t, at(t));
    a.on_velocity(Vec2::Zero(), at(t));
    step(a, t);
    ASSERT_EQ(a.status().state, AgentState::kTracking) << t << " " << a.status().reason;
  }
  a.on_pose(Vec3::Zero(), kWall0 + 0.33, at(0.33));
  a.on_velocity(Vec2::Zero(), at(0.33));
  step(a, 0.33);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_NE(a.status().reason.find("partner right silent"), std::string::npos) << a.status().reason;
}

TEST_F(ControllerAgentTest, APartnerNeverHeardBlocksTheStart) {
  Agent a(config());
  ASSERT_TRUE(a.offer_plan(straight_plan(0.01), kWall0, at(0)).accepted);
  a.on_pose(Vec3::Zero(), kWall0, at(0.02));
  a.on_velocity(Vec2::Zero(), at(0.02));
  step(a, 0.02);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_NE(a.status().reason.find("not heard"), std::string::npos);
}

TEST_F(ControllerAgentTest, RunsAloneWhenThePartnerIsNotRequired) {
  AgentConfig c = config();
  c.controller.require_partner = false;
  Agent a(c);
  ASSERT_TRUE(a.offer_plan(straight_plan(0.01), kWall0, at(0)).accepted);
  a.on_pose(Vec3::Zero(), kWall0, at(0.02));
  a.on_velocity(Vec2::Zero(), at(0.02));
  step(a, 0.02);
  EXPECT_EQ(a.status().state, AgentState::kTracking);
}

TEST_F(ControllerAgentTest, APartnersOwnFaultStopsUsButEchoesDoNot) {
  Agent a(config());
  ASSERT_NO_FATAL_FAILURE(start_plan(a));
  ASSERT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
  feed(a, 0.03, Vec3::Zero(), Vec2::Zero(), AgentState::kStopped);
  partner(a, 0.03, AgentState::kStopped, "partner left silent for 310 ms");
  step(a, 0.03);
  EXPECT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
  feed(a, 0.04, Vec3::Zero(), Vec2::Zero(), AgentState::kStopped);
  partner(a, 0.04, AgentState::kStopped, "stop from operator");
  step(a, 0.04);
  EXPECT_EQ(a.status().state, AgentState::kTracking) << a.status().reason;
  feed(a, 0.05, Vec3::Zero(), Vec2::Zero(), AgentState::kStopped);
  partner(a, 0.05, AgentState::kStopped, "stale pose: none for 120 ms");
  step(a, 0.05);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_NE(a.status().reason.find("partner right stopped: stale pose"), std::string::npos);
}

TEST_F(ControllerAgentTest, RefusesAPlanWithMorePointsThanTheBound) {
  AgentConfig c = config();
  c.safety.max_plan_points = 11;
  Agent a(c);
  EXPECT_TRUE(a.offer_plan(straight_plan(), kWall0, at(0)).accepted);  // 11 points
  AgentPlan p = straight_plan(1.0, 9);
  p.left.push_back({2.2, 0.44, 0.0, 0.0});
  p.right.push_back({2.2, 0.44, 1.0, 0.0});
  const auto d = a.offer_plan(p, kWall0, at(0));
  EXPECT_FALSE(d.accepted);
  EXPECT_EQ(d.reason,
            "plan 9 refused: it has 12 points in a trajectory, more than "
            "safety.max_plan_points (11)");
  EXPECT_EQ(a.status().plan_id, 7u);  // still the plan it accepted
}

TEST_F(ControllerAgentTest, TrackingErrorPastTheBoundStops) {
  Agent a(config());
  ASSERT_TRUE(a.offer_plan(straight_plan(0.01), kWall0, at(0)).accepted);
  feed(a, 0.02, {0.0, 0.5, 0.0});  // half a metre off the plan
  const auto out = step(a, 0.02);
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_NE(a.status().reason.find("tracking error"), std::string::npos);
  EXPECT_FALSE(out.from_pose);
  EXPECT_EQ(out.torque.left, 0.0);
}

TEST_F(ControllerAgentTest, AWallClockJumpIsAStalePlan) {
  Agent a(config());
  ASSERT_NO_FATAL_FAILURE(start_plan(a));
  feed(a, 0.03);
  a.step(at(0.03), kWall0 + 0.53);  // wall clock stepped half a second
  EXPECT_EQ(a.status().state, AgentState::kStopped);
  EXPECT_NE(a.status().reason.find("stale plan"), std::string::npos);
}

// The whole loop through the agent: a plant driven by the agent's torques.
TEST_F(ControllerAgentTest, ExecutesAPlanHoldsThenGoesToZeroTorque) {
  for (const ControllerKind k : {ControllerKind::kMrac, ControllerKind::kModel}) {
    const std::string kind = to_string(k);
    Agent a(config(k));
    testing::FigureEight f;
    f.cruise = 0.2;  // a shorter run
    AgentPlan p;
    p.plan_id = 1;
    p.left_robot = "left";
    p.right_robot = "right";
    p.start_time = kWall0 + 0.5;
    p.left = testing::figure_eight(f);
    f.y_offset = 0.6;
    p.right = testing::figure_eight(f);
    ASSERT_TRUE(a.offer_plan(p, kWall0, at(0)).accepted);
    Plant plant(RobotParams::table_one(), Reference(p.left).at(0).q);
    Vec2 tau = Vec2::Zero();
    bool held = false;
    const double end = 0.5 + p.left.back().t + a.config().safety.hold_time + 0.5;
    for (int k = 0; k * 1e-3 < end; ++k) {
      const double t = k * 1e-3;
      if (k % 10 == 0) {
        feed(a, t, plant.q(), plant.v());
        const auto out = step(a, t);
        tau = {out.torque.right, out.torque.left};
        held = held || a.status().state == AgentState::kHolding;
        ASSERT_NE(a.status().state, AgentState::kStopped) << kind << " " << a.status().reason;
      }
      // The wheels roll against the resistance the agent's default model-based law knows.
      plant.step(testing::after_rolling_resistance(tau, plant, 0.03), 1e-3);
    }
    EXPECT_TRUE(held) << kind;
    EXPECT_EQ(a.status().state, AgentState::kDone) << kind;
    EXPECT_EQ(tau, Vec2::Zero());
    EXPECT_LT(a.status().tracking_error_rms, 0.005) << kind;
    EXPECT_LT(plant.v().norm(), 0.01) << kind;  // at rest at the end
  }
}

TEST_F(ControllerAgentTest, RejectsBadConfig) {
  AgentConfig c = config();
  c.robot = "";
  EXPECT_THROW(Agent{c}, std::invalid_argument);  // --robot missing
  c.robot = "alpha";
  EXPECT_THROW(Agent{c}, std::invalid_argument);  // no default partner
  c.controller.partner = "alpha";
  EXPECT_THROW(Agent{c}, std::invalid_argument);
  c = config();
  c.controller.realtime_priority = 100;
  EXPECT_THROW(Agent{c}, duo::config::ConfigError);
  c = config();
  c.safety.pose_timeout = 0;
  try {
    Agent a{c};
    FAIL();
  } catch (const duo::config::ConfigError& e) {
    EXPECT_EQ(e.key_path(), "safety.pose_timeout");
  }
  duo::RobotDescription no_torque;
  no_torque.torque_limit = 0;  // the controllers' limit comes from the description
  EXPECT_THROW((Agent{config(), no_torque}), duo::config::ConfigError);
}

}  // namespace
}  // namespace duo::controller
