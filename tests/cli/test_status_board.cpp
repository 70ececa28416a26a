// duo status's screen (cli/src/status/status_board.*) on made-up samples and arrival times: each
// source fresh within its limit, STALE past it, MISSING when never heard; each section's line;
// what makes the command exit 1.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "status/status_board.hpp"

namespace duo::cli::status {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;

constexpr double kNow = 1000.0;  // the fake steady clock [s]

mission::RobotView running_robot() {
  mission::RobotView r;
  r.bridge_state = hardware_bridge::BridgeState::kRunning;
  r.bridge_state_text = "running";
  r.bridge_cycle = {500.0, 0.002, 0.00213, 0.0031, 2};
  r.bus_errors = 3;
  r.bus_retries = 4;
  r.servos = {{1, "left_wheel", 38.5, 12.1, 0.1, 0, false},
              {2, "right_wheel", 41.0, 12.0, 0.1, 0x04, true}};
  r.bridge_heard = kNow - 0.05;
  r.controller_state = controller::AgentState::kTracking;
  r.controller_state_text = "tracking";
  r.controller_law = "mrac";
  r.plan_id = 7;
  r.tracking_error = 0.012;
  r.tracking_error_rms = 0.010;
  r.tracking_error_max = 0.031;
  r.payload_mass_estimate = 0.25;
  r.drag_force_estimate = 1.5;
  r.controller_heard = kNow - 0.05;
  r.localizer_state_text = "tracking";
  r.match_quality = 0.93;
  r.beams_used = 350;
  r.scan_rate_hz = 5.0;
  r.localizer_heard = kNow - 0.4;
  return r;
}

StatusInput duo_running() {
  StatusInput in;
  in.robots = {{"left", running_robot()}, {"right", running_robot()}};
  in.now = kNow;
  return in;
}

//! The one line that starts with `label` and names `robot` ("" for the planner and mission).
std::string line_of(const Screen& s, const std::string& label, const std::string& robot) {
  for (const auto& l : s.lines) {
    if (l.rfind(label + " ", 0) != 0) continue;
    if (robot.empty() || l.find(" " + robot + " ") != std::string::npos) return l;
  }
  return "";
}

TEST(FreshnessTest, MissingWhenNeverHeardStaleAfterItsLimit) {
  EXPECT_EQ(freshness(0, kNow, 0.3), Freshness::kMissing);
  EXPECT_EQ(freshness(kNow - 0.3, kNow, 0.3), Freshness::kFresh);
  EXPECT_EQ(freshness(kNow - 0.31, kNow, 0.3), Freshness::kStale);
}

TEST(StatusBoardTest, ARunningDuoShowsEachSectionAndNoProblem) {
  const Screen s = render(duo_running());
  EXPECT_THAT(s.problems, IsEmpty());
  EXPECT_EQ(s.lines.back(), "ok: every bridge and controller heard");
  EXPECT_EQ(line_of(s, "bridge", "left"),
            "bridge     left   running  cycle 500.0 Hz, period p99 2.13 ms max 3.10 ms, 2 "
            "overruns  bus errors 3 (4 retries)");
  const auto servo = std::find_if(s.lines.begin(), s.lines.end(), [](const std::string& l) {
    return l.find("servo 2") != std::string::npos;
  });
  ASSERT_NE(servo, s.lines.end());
  EXPECT_THAT(*servo, AllOf(HasSubstr("41.0 C"), HasSubstr("12.00 V"),
                            HasSubstr("hardware errors: overheating"), HasSubstr("ALERT")));
  EXPECT_EQ(line_of(s, "controller", "right"),
            "controller right  tracking  mrac  plan 7  error 0.012 m (rms 0.010 max 0.031)  "
            "payload 0.25 kg  drag 1.50 N");
  EXPECT_EQ(line_of(s, "localizer", "left"),
            "localizer  left   tracking  match 0.93 (350 beams)  scan 5.0 Hz");
  EXPECT_EQ(line_of(s, "planner", ""), "planner           not seen (nothing serves /duo/plan)");
  EXPECT_EQ(line_of(s, "mission", ""), "mission           none (nothing on /duo/mission)");
  EXPECT_EQ(line_of(s, "clock", "left"), "");  // not measured: no clock lines
}

TEST(StatusBoardTest, ABridgeGoesStaleAfterItsLimitAndIsAProblem) {
  StatusInput in = duo_running();
  in.robots[1].second.bridge_heard = kNow - 0.29;
  EXPECT_THAT(render(in).problems, IsEmpty());
  in.now = kNow + 0.02;  // 0.31 s since it was heard
  const Screen s = render(in);
  EXPECT_THAT(line_of(s, "bridge", "right"),
              HasSubstr("bridge     right  STALE 0.3 s (limit 0.3 s), was running  cycle"));
  EXPECT_THAT(line_of(s, "bridge", "left"), Not(HasSubstr("STALE")));
  EXPECT_THAT(s.problems, ::testing::ElementsAre("bridge right STALE"));
  EXPECT_EQ(s.lines.back(), "1 problem: bridge right STALE");
}

TEST(StatusBoardTest, NeverHeardIsMissingNamingTheTopic) {
  StatusInput in = duo_running();
  in.robots[0].second = mission::RobotView{};
  const Screen s = render(in);
  EXPECT_EQ(line_of(s, "bridge", "left"), "bridge     left   MISSING (no /duo/left/bridge_status)");
  EXPECT_EQ(line_of(s, "controller", "left"),
            "controller left   MISSING (no /duo/left/controller_status)");
  EXPECT_EQ(line_of(s, "localizer", "left"),
            "localizer  left   MISSING (no /duo/left/localizer_status)");
  // A localiser is not the command's concern (a simulator publishes the poses instead).
  EXPECT_THAT(s.problems, ::testing::ElementsAre("bridge left MISSING", "controller left MISSING"));
  EXPECT_EQ(s.lines.back(), "2 problems: bridge left MISSING; controller left MISSING");
}

TEST(StatusBoardTest, ALocalizerAndTheMissionGoStaleAfterTheirLongerLimits) {
  StatusInput in = duo_running();
  in.robots[0].second.localizer_heard = kNow - 1.4;
  in.mission = mission::MissionProgress{};
  in.mission->scenario = "open-3";
  in.mission->state = mission::MissionPhase::kExecuting;
  in.mission->plan_id = 7;
  in.mission->elapsed = 12.3;
  in.mission->progress = 0.41;
  in.mission->objects_total = 3;
  in.mission->objects_in_net = 1;
  in.mission_heard = kNow - 1.4;
  Screen s = render(in);
  EXPECT_THAT(line_of(s, "localizer", "left"), Not(HasSubstr("STALE")));
  EXPECT_EQ(line_of(s, "mission", ""),
            "mission           open-3 plan 7: executing 12.3 s (41 %), objects in net 1/3");
  in.now = kNow + 0.2;
  s = render(in);
  EXPECT_THAT(line_of(s, "localizer", "left"),
              HasSubstr("localizer  left   STALE 1.6 s (limit 1.5 s), was tracking  match"));
  EXPECT_THAT(line_of(s, "mission", ""),
              HasSubstr("mission           STALE 1.6 s (limit 1.5 s), was open-3 plan 7"));
  EXPECT_THAT(s.problems, IsEmpty());
}

TEST(StatusBoardTest, ABridgeInFaultIsAProblemWithItsReason) {
  StatusInput in = duo_running();
  auto& r = in.robots[0].second;
  r.bridge_state = hardware_bridge::BridgeState::kFault;
  r.bridge_state_text = "fault";
  r.bridge_reason = "servo 1: overload";
  const Screen s = render(in);
  EXPECT_THAT(line_of(s, "bridge", "left"), HasSubstr("left   fault (servo 1: overload)  cycle"));
  EXPECT_THAT(s.problems, ::testing::ElementsAre("bridge left fault"));
}

TEST(StatusBoardTest, ThePlannerFromDiscoveryItsLoadAndItsLastProgress) {
  StatusInput in = duo_running();
  in.planner.servers = {"/duo/planner"};
  EXPECT_EQ(line_of(render(in), "planner", ""),
            "planner           /duo/planner serves /duo/plan  (no /duo/planner/status heard)");

  in.planner.load = PlannerLoadView{3, 1, 2, 8, 7, 1, 4, "r6", "ok", 0.84};
  in.planner.load_heard = kNow - 0.5;
  in.planner.progress = PlanProgressView{"r7", "optimize", 41, 1234.4, 0.8};
  in.planner.progress_heard = kNow - 2.0;
  const Screen s = render(in);
  EXPECT_EQ(line_of(s, "planner", ""),
            "planner           /duo/planner serves /duo/plan  busy 1/3 workers, queue 2/8  "
            "accepted 7 refused 1 finished 4 (last: r6 ok in 0.8 s)");
  const auto at = std::find(s.lines.begin(), s.lines.end(), line_of(s, "planner", ""));
  ASSERT_NE(at + 1, s.lines.end());
  EXPECT_EQ(*(at + 1),
            "                  last progress 2.0 s ago: request r7 optimize, iteration 41, cost "
            "1234, 0.8 s in");
  EXPECT_TRUE(s.problems.empty());  // planning may be local: never a problem

  in.planner.load_heard = kNow - 3.5;  // 1 Hz: stale after 3 s
  EXPECT_THAT(line_of(render(in), "planner", ""),
              HasSubstr("/duo/plan  STALE 3.5 s (limit 3 s), was busy 1/3 workers"));
}

TEST(StatusBoardTest, ClockOffsetsPerRobotOffBeyondTheTolerance) {
  StatusInput in = duo_running();
  in.clocks = std::vector<mission::ClockReading>{
      {"bridge-left", 0.00012, 0.0004, ""},
      {"controller-left", -0.035, 0.0006, ""},
      {"bridge-right", std::nullopt, 0, "no server"},
  };
  const Screen s = render(in);
  EXPECT_EQ(line_of(s, "clock", "left"),
            "clock      left   bridge +0.12 ms (+-0.20 ms)  controller -35.00 ms (+-0.30 ms) OFF "
            "(beyond 20 ms)");
  EXPECT_EQ(line_of(s, "clock", "right"), "clock      right  bridge not measured");
}

}  // namespace
}  // namespace duo::cli::status
