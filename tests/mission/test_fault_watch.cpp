// What ends a running mission: each fault on its own, and a ready duo that runs on.
#include <gtest/gtest.h>

#include "duo/mission/fault_watch.hpp"

namespace duo::mission {
namespace {

using controller::AgentState;
using hardware_bridge::BridgeState;

MonitorSnapshot tracking(double now) {
  MonitorSnapshot s;
  for (RobotView* r : {&s.left, &s.right}) {
    r->bridge_state = BridgeState::kRunning;
    r->bridge_state_text = "running";
    r->bridge_heard = now - 0.05;
    r->controller_state = AgentState::kTracking;
    r->controller_state_text = "tracking";
    r->controller_heard = now - 0.05;
    r->plan_id = 7;
    r->pose = PoseSample{};
    r->pose_heard = now - 0.01;
  }
  s.taken = now;
  return s;
}

TEST(FaultWatch, ATrackingDuoRunsOn) {
  FaultWatch w{MissionRules{}};
  EXPECT_FALSE(w.check(tracking(10), 7, true));
}

TEST(FaultWatch, AStatusOrPoseStaleForHalfASecondEndsIt) {
  {
    FaultWatch w{MissionRules{}};
    auto s = tracking(10);
    s.right.controller_heard = 9.4;
    const auto f = w.check(s, 7, true);
    ASSERT_TRUE(f);
    EXPECT_NE(f->find("controller-right silent"), std::string::npos) << *f;
  }
  {
    FaultWatch w{MissionRules{}};
    auto s = tracking(10);
    s.left.bridge_heard = 9.4;
    ASSERT_TRUE(w.check(s, 7, true));
  }
  {
    FaultWatch w{MissionRules{}};
    auto s = tracking(10);
    s.left.pose_heard = 9.45;
    const auto f = w.check(s, 7, true);
    ASSERT_TRUE(f);
    EXPECT_NE(f->find("pose-left stale"), std::string::npos) << *f;
    s.left.pose_heard = 9.55;
    EXPECT_FALSE(FaultWatch{MissionRules{}}.check(s, 7, true));
  }
}

TEST(FaultWatch, AStoppedControllerOrOneOffThePlanEndsIt) {
  FaultWatch w{MissionRules{}};
  auto s = tracking(10);
  s.left.controller_state = AgentState::kStopped;
  s.left.controller_reason = "tracking error 0.25 m";
  const auto f = w.check(s, 7, true);
  ASSERT_TRUE(f);
  EXPECT_EQ(*f, "controller-left stopped: tracking error 0.25 m");
  auto other = tracking(10);
  other.right.plan_id = 8;
  EXPECT_TRUE(FaultWatch{MissionRules{}}.check(other, 7, true));
  EXPECT_FALSE(FaultWatch{MissionRules{}}.check(other, 7, false));  // not yet acknowledged
}

TEST(FaultWatch, ABridgeDropoutIsAllowedItsGrace) {
  FaultWatch w{MissionRules{}};
  auto s = tracking(10);
  EXPECT_FALSE(w.check(s, 7, true));
  s.left.bridge_state = BridgeState::kDisconnected;
  s.left.bridge_state_text = "disconnected";
  EXPECT_FALSE(w.check(s, 7, true));
  s = tracking(10.6);
  s.left.bridge_state = BridgeState::kDisconnected;
  EXPECT_TRUE(w.check(s, 7, true));
}

TEST(PlanId, NewIdsFollowTheClockAndNeverRepeatOneHeard) {
  EXPECT_EQ(next_plan_id(1766000000.7, 0), 1766000000u);
  EXPECT_EQ(next_plan_id(1766000000.7, 1766000000), 1766000001u);  // twice in one second
  EXPECT_EQ(next_plan_id(5.0, 1766000000), 1766000001u);           // a clock far behind
  EXPECT_NE(next_plan_id(1766000000.0, 0), 1u);
}

}  // namespace
}  // namespace duo::mission
