// The preflight: every check passes on a ready duo, and each failure is named on its own line.
#include <gtest/gtest.h>

#include <algorithm>

#include "duo/mission/preflight.hpp"

namespace duo::mission {
namespace {

using controller::AgentState;
using hardware_bridge::BridgeState;

constexpr double kNow = 1000.0;  // steady clock of the snapshot

core::Plan two_point_plan() {
  core::Plan p;
  p.scenario = "open-3";
  p.net_length = 1.2;
  p.left = {{0, 1.0, 1.0, 0.0}, {1, 2.0, 1.0, 0.0}};
  p.right = {{0, 1.0, 2.0, 0.0}, {1, 2.0, 2.0, 0.0}};
  return p;
}

RobotView ready_robot(double x, double y) {
  RobotView r;
  r.bridge_state = BridgeState::kRunning;
  r.bridge_state_text = "running";
  r.bridge_heard = kNow - 0.05;
  r.controller_state = AgentState::kIdle;
  r.controller_state_text = "idle";
  r.controller_law = "mrac";
  r.controller_heard = kNow - 0.05;
  r.net_length = 1.2;
  r.pose = PoseSample{0, x, y, 0.0};
  r.pose_heard = kNow - 0.01;
  r.pose_rate_hz = 100;
  return r;
}

PreflightInput ready_input() {
  PreflightInput in;
  in.plan = two_point_plan();
  in.snapshot.left = ready_robot(1.0, 1.0);
  in.snapshot.right = ready_robot(1.0, 2.0);
  in.snapshot.taken = kNow;
  in.feasibility = core::FeasibilityReport{};
  in.scenario_name = "open-3";
  in.clocks = {{"controller-left", 0.001, 0.0005, ""}, {"controller-right", -0.002, 0.0004, ""}};
  return in;
}

const CheckLine& line(const std::vector<CheckLine>& lines, const std::string& name) {
  const auto it =
      std::find_if(lines.begin(), lines.end(), [&](const CheckLine& l) { return l.name == name; });
  if (it == lines.end()) throw std::runtime_error("no line " + name);
  return *it;
}

// Only `name` failed, and its detail says `words`.
void expect_only_failure(const PreflightInput& in, const std::string& name,
                         const std::string& words) {
  const auto lines = run_preflight(in, MissionRules{});
  EXPECT_FALSE(preflight_passed(lines));
  for (const auto& l : lines) {
    if (l.name == name) {
      EXPECT_EQ(l.level, CheckLevel::kFailed) << format_check(l);
      EXPECT_NE(l.detail.find(words), std::string::npos) << format_check(l);
    } else {
      EXPECT_NE(l.level, CheckLevel::kFailed) << format_check(l);
    }
  }
}

TEST(Preflight, AReadyDuoPassesEveryCheck) {
  const auto lines = run_preflight(ready_input(), MissionRules{});
  EXPECT_TRUE(preflight_passed(lines));
  for (const auto& l : lines) EXPECT_EQ(l.level, CheckLevel::kOk) << format_check(l);
  // bridges, controllers, poses, the plan, two clocks, the net
  EXPECT_EQ(lines.size(), 10u);
  EXPECT_NE(line(lines, "clock controller-left").detail.find("+1.0 ms"), std::string::npos);
}

TEST(Preflight, AMissingBridgeIsNamed) {
  auto in = ready_input();
  in.snapshot.right.bridge_heard = 0;
  expect_only_failure(in, "bridge-right", "no bridge_status heard");
}

TEST(Preflight, AStaleBridgeStatusFails) {
  auto in = ready_input();
  in.snapshot.left.bridge_heard = kNow - 2.0;
  expect_only_failure(in, "bridge-left", "2.00 s old");
}

TEST(Preflight, AnEngagedStopSaysHowToReleaseIt) {
  auto in = ready_input();
  in.snapshot.left.bridge_stop_engaged = true;
  in.snapshot.left.bridge_state = BridgeState::kStopped;
  in.snapshot.left.bridge_reason = "stop from operator: lunch";
  expect_only_failure(in, "bridge-left", "duo stop --release");
}

TEST(Preflight, AControllerNotIdleOrDoneFails) {
  for (const auto state : {AgentState::kWaiting, AgentState::kTracking, AgentState::kStopped}) {
    auto in = ready_input();
    in.snapshot.right.controller_state = state;
    in.snapshot.right.controller_state_text = controller::to_string(state);
    expect_only_failure(in, "controller-right", controller::to_string(state));
  }
  auto done = ready_input();
  done.snapshot.left.controller_state = AgentState::kDone;
  EXPECT_TRUE(preflight_passed(run_preflight(done, MissionRules{})));
}

TEST(Preflight, APoseFarFromThePlansStartFails) {
  auto in = ready_input();
  in.snapshot.left.pose->x += 0.11;
  expect_only_failure(in, "pose-left", "0.110 m");
  auto turned = ready_input();
  turned.snapshot.right.pose->phi = 0.15;
  expect_only_failure(turned, "pose-right", "0.150 rad");
  auto near = ready_input();
  near.snapshot.left.pose->x += 0.09;
  near.snapshot.left.pose->phi = 2 * 3.141592653589793 - 0.05;  // the same heading, wrapped
  EXPECT_TRUE(preflight_passed(run_preflight(near, MissionRules{})));
}

TEST(Preflight, AStaleOrSlowPoseFails) {
  auto stale = ready_input();
  stale.snapshot.left.pose_heard = kNow - 0.3;
  expect_only_failure(stale, "pose-left", "0.30 s old");
  auto slow = ready_input();
  slow.snapshot.right.pose_rate_hz = 12;
  expect_only_failure(slow, "pose-right", "12 Hz");
  auto none = ready_input();
  none.snapshot.right.pose.reset();
  expect_only_failure(none, "pose-right", "no /duo/right/pose heard");
}

TEST(Preflight, AnInfeasiblePlanFailsNamingItsFirstViolation) {
  auto in = ready_input();
  core::FeasibilityReport bad;
  bad.feasible = false;
  bad.violations.push_back({core::FeasibilityCheck::kEnds, std::string("left"), 0, "off start"});
  in.feasibility = bad;
  expect_only_failure(in, "plan", "1 violation, the first: check 1");
  auto none = ready_input();
  none.feasibility.reset();
  none.scenario_problem = "no scenario to check it against";
  expect_only_failure(none, "plan", "no scenario");
}

TEST(Preflight, AClockOffBy50MsFails) {
  auto in = ready_input();
  in.clocks[1].offset = 0.050;
  expect_only_failure(in, "clock controller-right",
                      "offset +50.0 ms (round trip 0.4 ms), over 20 ms");
  auto unreachable = ready_input();
  unreachable.clocks[0].offset.reset();
  unreachable.clocks[0].error = "no server for /duo/left/controller/clock";
  expect_only_failure(unreachable, "clock controller-left", "no server");
}

TEST(Preflight, ANetMismatchIsOnlyAWarning) {
  auto in = ready_input();
  in.snapshot.left.net_length = 1.45;
  const auto lines = run_preflight(in, MissionRules{});
  EXPECT_TRUE(preflight_passed(lines));
  EXPECT_EQ(line(lines, "net").level, CheckLevel::kWarning);
  EXPECT_NE(line(lines, "net").detail.find("controller-left is configured for a 1.450 m net"),
            std::string::npos);
  auto unset = ready_input();
  unset.snapshot.right.net_length = 0;
  EXPECT_EQ(line(run_preflight(unset, MissionRules{}), "net").level, CheckLevel::kWarning);
}

TEST(Preflight, AngleDifferenceWraps) {
  EXPECT_NEAR(angle_difference(3.1, -3.1), 2 * 3.141592653589793 - 6.2, 1e-12);
  EXPECT_NEAR(angle_difference(0.2, -0.1), 0.3, 1e-12);
}

}  // namespace
}  // namespace duo::mission
