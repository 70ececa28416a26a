// The mission's rules: a bridge's grace, a plan's acknowledgement by its id, the wheels at
// zero after a stop, and the rules' own bounds.
#include <gtest/gtest.h>

#include "duo/common/config.hpp"
#include "duo/mission/rules.hpp"

namespace duo::mission {
namespace {

using controller::AgentState;
using hardware_bridge::BridgeState;

RobotView bridge(BridgeState state, const std::string& text, const std::string& reason = "") {
  RobotView v;
  v.bridge_state = state;
  v.bridge_state_text = text;
  v.bridge_reason = reason;
  return v;
}

const RobotView kRunning = bridge(BridgeState::kRunning, "running");
const RobotView kDisconnected =
    bridge(BridgeState::kDisconnected, "disconnected", "no reply from the wheels for 25 cycles");
const RobotView kInitializing = bridge(BridgeState::kInitializing, "initializing");

TEST(BridgeWatchTest, ADropoutThatComesBackWithinTheGraceIsNotAFault) {
  BridgeWatch watch("left", 0.5);
  EXPECT_FALSE(watch.update(kRunning, 10.0));
  EXPECT_FALSE(watch.update(kDisconnected, 10.1));
  EXPECT_FALSE(watch.update(kInitializing, 10.3));
  EXPECT_FALSE(watch.update(kDisconnected, 10.55));  // 0.45 s out, still within
  EXPECT_FALSE(watch.update(kRunning, 10.58));
  EXPECT_EQ(watch.recovered(), 1);
  // The grace starts again at the next dropout.
  EXPECT_FALSE(watch.update(kDisconnected, 20.0));
  EXPECT_FALSE(watch.update(kRunning, 20.4));
  EXPECT_EQ(watch.recovered(), 2);
}

TEST(BridgeWatchTest, ADropoutThatLastsBeyondTheGraceEndsTheMissionNamingTheBridge) {
  BridgeWatch watch("right", 0.5);
  EXPECT_FALSE(watch.update(kRunning, 10.0));
  EXPECT_FALSE(watch.update(kDisconnected, 10.1));
  EXPECT_FALSE(watch.update(kInitializing, 10.4));  // re-initialising is still out
  const auto fault = watch.update(kInitializing, 10.61);
  ASSERT_TRUE(fault);
  EXPECT_NE(fault->find("bridge-right"), std::string::npos) << *fault;
  EXPECT_NE(fault->find("disconnected: no reply from the wheels"), std::string::npos) << *fault;
  EXPECT_NE(fault->find("500 ms grace"), std::string::npos) << *fault;
  EXPECT_EQ(watch.recovered(), 0);
}

TEST(BridgeWatchTest, AStoppedBridgeEndsTheMissionAtOnce) {
  BridgeWatch watch("left", 5.0);
  EXPECT_FALSE(watch.update(kRunning, 10.0));
  const auto fault =
      watch.update(bridge(BridgeState::kStopped, "stopped", "a /duo/stop is engaged"), 10.01);
  ASSERT_TRUE(fault);
  EXPECT_EQ(*fault, "bridge-left is stopped: a /duo/stop is engaged");
}

TEST(BridgeWatchTest, BeforeItsFirstRunningOnlyAStopIsAFault) {
  // A first initialisation that fails and is retried: the stack's start deadline covers it.
  BridgeWatch watch("left", 0.5);
  EXPECT_FALSE(watch.update(kInitializing, 0.0));
  EXPECT_FALSE(watch.update(bridge(BridgeState::kFault, "fault", "no reply from servo ID 1"), 0.2));
  EXPECT_FALSE(watch.update(kDisconnected, 3.0));
  EXPECT_FALSE(watch.update(kRunning, 4.0));
  EXPECT_EQ(watch.recovered(), 0);
  EXPECT_TRUE(watch.update(bridge(BridgeState::kStopped, "stopped"), 0.0));
}

TEST(BridgeWatchTest, AStateTheDemoDoesNotKnowIsNeitherRunningNorOut) {
  BridgeWatch watch("left", 0.5);
  EXPECT_FALSE(watch.update(kRunning, 10.0));
  RobotView unknown;
  unknown.bridge_state_text = "rebooting";
  EXPECT_FALSE(watch.update(unknown, 10.1));
  EXPECT_FALSE(watch.update(unknown, 20.0));
}

RobotView agent(unsigned plan_id, AgentState state) {
  RobotView v;
  v.plan_id = plan_id;
  v.controller_state = state;
  return v;
}

TEST(PlanAcknowledgementTest, AcceptedIsOurPlanIdWithThePlanInHand) {
  for (AgentState s :
       {AgentState::kWaiting, AgentState::kTracking, AgentState::kHolding, AgentState::kDone}) {
    EXPECT_TRUE(has_accepted(agent(7, s), 7));
  }
  EXPECT_FALSE(has_accepted(agent(7, AgentState::kIdle), 7));
  EXPECT_FALSE(has_accepted(agent(7, AgentState::kStopped), 7));
  EXPECT_FALSE(has_accepted(RobotView{}, 7));  // nothing heard yet
}

TEST(PlanAcknowledgementTest, AnAgentStillOnItsPreviousPlanIdHasNotAcceptedOursWhateverItSays) {
  // A refusal leaves the agent's plan id at its previous value; its reason is not read.
  RobotView refused = agent(6, AgentState::kWaiting);
  refused.controller_reason = "plan 7 accepted";  // words do not count
  EXPECT_FALSE(has_accepted(refused, 7));
  RobotView idle = agent(0, AgentState::kIdle);
  idle.controller_reason = "";  // a refusal that says nothing is a refusal too
  EXPECT_FALSE(has_accepted(idle, 7));
}

RobotView stopped_bridge(bool engaged, std::vector<double> current) {
  RobotView v = bridge(BridgeState::kStopped, "stopped", "a /duo/stop is engaged");
  v.bridge_stop_engaged = engaged;
  for (const double a : current) {
    ServoView servo;
    servo.current_a = a;
    v.servos.push_back(servo);
  }
  return v;
}

TEST(WheelsAtZeroTest, StoppedWithTheStopEngagedAndBothServosReadingZeroCurrent) {
  EXPECT_TRUE(wheels_at_zero(stopped_bridge(true, {0.0, 0.0})));
  EXPECT_FALSE(wheels_at_zero(stopped_bridge(true, {0.0, 0.0269})));  // not yet written
  EXPECT_FALSE(wheels_at_zero(stopped_bridge(true, {-0.0269, 0.0})));
  EXPECT_FALSE(wheels_at_zero(stopped_bridge(false, {0.0, 0.0})));
  EXPECT_FALSE(wheels_at_zero(stopped_bridge(true, {})));  // no servo read back
  RobotView running = kRunning;  // zero current while driving is not a stop
  running.servos.resize(2);      // both reading zero current
  EXPECT_FALSE(wheels_at_zero(running));
}

TEST(MissionRulesTest, EachFieldHasItsUnitAndRule) {
  EXPECT_NO_THROW(config::validate(MissionRules{}, "duo demo", "mission"));
  const auto refused = [](const std::string& yaml) {
    try {
      config::read_text<MissionRules>(yaml, "demo.yaml");
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused("bridge_grace: 0"),
            "error: demo.yaml: bridge_grace: must be in (0, 5] s, got 0");
  EXPECT_EQ(refused("bridge_grace: 10"),
            "error: demo.yaml: bridge_grace: must be in (0, 5] s, got 10");
  EXPECT_EQ(refused("ack_margin: 3"),
            "error: demo.yaml: ack_margin: must be shorter than start_delay (3 s)");
  EXPECT_EQ(refused("plan_resend: 0.001"),
            "error: demo.yaml: plan_resend: must be in [0.05, 5] s, got 0.001");
  EXPECT_EQ(refused("pacing: {wheel_speed: 0}"),
            "error: demo.yaml: pacing.wheel_speed: must be in (0, 10] m/s, got 0");
  EXPECT_EQ(refused("pacing: {wheel_speed: 0.15, wheel_acceleration: 0.5}"), "accepted");
  EXPECT_EQ(refused("bridge_grace: 1.5\nstop_timeout: 2"), "accepted");
}

}  // namespace
}  // namespace duo::mission
