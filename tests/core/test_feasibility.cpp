// The eight checks of plan.md. A hand-built plan on a small scenario passes them all; each
// variant breaks exactly one check, and the expected violations are counted by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "duo/core/feasibility.hpp"

namespace duo::core {
namespace {

// A 4 x 3 m room with one obstacle, one object at (2.0, 1.7); the duo drives along +x from
// x = 0.5 to 3.5, the left robot at y = 2.0, the right at y = 1.4 (0.6 m apart).
const std::string kScenario = R"(name: small
map:
  resolution: 0.05
  size: [4.0, 3.0]
  obstacles:
    - {center: [2.0, 0.5], size: [0.4, 0.4]}
objects:
  - {position: [2.0, 1.7]}
start: {left: [0.5, 2.0, 0.0], right: [0.5, 1.4, 0.0]}
goal: {left: [3.5, 2.0, 0.0], right: [3.5, 1.4, 0.0]}
robot: {radius: 0.21}
net: {length: 1.0}
)";
constexpr int kN = 61;  // 3.0 m in steps of 0.05 m

Scenario scenario(const std::string& extra_obstacle = "", const std::string& extra_object = "") {
  std::string text = kScenario;
  if (!extra_obstacle.empty()) {
    text.replace(text.find("objects:"), 0, "    - " + extra_obstacle + "\n");
  }
  if (!extra_object.empty()) text.replace(text.find("start:"), 0, "  - " + extra_object + "\n");
  return parse_scenario(text, "small.yaml");
}

Plan straight_plan() {
  Plan p;
  p.scenario = "small";
  p.status = PlanStatus::kOk;
  p.net_length = 1.0;
  p.d_min = separation_min(1.0, 0.21);
  p.step_time = 0.2;
  for (int i = 0; i < kN; ++i) {
    const double x = 0.5 + 0.05 * i;
    p.left.push_back({0.2 * i, x, 2.0, 0.0});
    p.right.push_back({0.2 * i, x, 1.4, 0.0});
  }
  return p;
}

std::vector<int> indices(const FeasibilityReport& r) {
  std::vector<int> out;
  for (const auto& v : r.violations) out.push_back(v.index);
  return out;
}

std::vector<int> range(int from, int to) {  // [from, to]
  std::vector<int> out;
  for (int i = from; i <= to; ++i) out.push_back(i);
  return out;
}

// Every violation is of `check`, named `name`, for `robot` (nullopt: none applies).
void expect_only(const FeasibilityReport& r, int check, const char* name,
                 std::optional<std::string> robot) {
  EXPECT_FALSE(r.feasible);
  ASSERT_FALSE(r.violations.empty());
  for (const auto& v : r.violations) {
    EXPECT_EQ(check_number(v.check), check) << to_string(v.check) << ": " << v.detail;
    EXPECT_STREQ(to_string(v.check), name);
    EXPECT_EQ(v.robot, robot) << v.detail;
    EXPECT_FALSE(v.detail.empty());
  }
}

TEST(Feasibility, SeparationMinIsTheLargerOfTenPercentAndTwoRadii) {
  EXPECT_DOUBLE_EQ(separation_min(1.45, 0.21), 0.42);
  EXPECT_DOUBLE_EQ(separation_min(6.0, 0.21), 0.6);
}

TEST(Feasibility, TheStraightPlanPassesEveryCheck) {
  const FeasibilityReport r = check_plan(scenario(), straight_plan());
  EXPECT_TRUE(r.feasible);
  EXPECT_TRUE(r.violations.empty()) << r.violations.front().detail;
}

TEST(Feasibility, Check1EndsOffTheStartAndGoalPose) {
  Plan p = straight_plan();
  for (auto& pt : p.left) pt.y += 0.015;  // 1.5 cm off at both ends; nothing else changes
  const FeasibilityReport r = check_plan(scenario(), p);
  expect_only(r, 1, "ends", "left");
  EXPECT_THAT(indices(r), ::testing::ElementsAre(0, kN - 1));
  EXPECT_THAT(r.violations[0].detail, ::testing::HasSubstr("0.015 m"));
}

TEST(Feasibility, Check1AllowsTheTolerances) {
  Plan p = straight_plan();
  for (auto& pt : p.left) pt.y += 0.009;
  p.right.front().phi = 0.019;
  p.right.back().phi = -0.019;
  // The right robot's end headings then turn 0.019 rad in a step: within step_turn_max.
  EXPECT_TRUE(check_plan(scenario(), p).feasible);
}

TEST(Feasibility, Check2StepTooLong) {
  Plan p = straight_plan();
  p.left[20].x += 0.01;  // step 19 is 0.06 m (> 0.0505), step 20 is 0.04 m
  const FeasibilityReport r = check_plan(scenario(), p);
  expect_only(r, 2, "steps", "left");
  EXPECT_THAT(indices(r), ::testing::ElementsAre(19));
  EXPECT_THAT(r.violations[0].detail, ::testing::HasSubstr("moves 0.0600 m"));
}

TEST(Feasibility, Check2TurnTooSharp) {
  Plan p = straight_plan();
  p.right[20].phi = 0.15;  // turns 0.15 rad in and out (> 0.101), still within 0.35 of motion
  const FeasibilityReport r = check_plan(scenario(), p);
  expect_only(r, 2, "steps", "right");
  EXPECT_THAT(indices(r), ::testing::ElementsAre(19, 20));
}

TEST(Feasibility, Check2AllowsOnePercent) {
  Plan p = straight_plan();
  p.left[20].x += 0.0004;  // 0.0504 m: within 0.05 + 1 %
  EXPECT_TRUE(check_plan(scenario(), p).feasible);
}

TEST(Feasibility, Check3NetTooShortForTheSeparation) {
  Plan p = straight_plan();
  p.net_length = 0.55;  // 0.6 m apart > 0.55 + 0.01 at every point
  const FeasibilityReport r = check_plan(scenario(), p);
  expect_only(r, 3, "separation", std::nullopt);
  EXPECT_EQ(indices(r), range(0, kN - 1));
}

TEST(Feasibility, Check3TooCloseForALongNet) {
  Plan p = straight_plan();
  p.net_length = 7.0;  // d_min = max(0.7, 0.42) = 0.7: 0.6 m apart is too close
  const FeasibilityReport r = check_plan(scenario(), p);
  expect_only(r, 3, "separation", std::nullopt);
  EXPECT_EQ(indices(r), range(0, kN - 1));
  p.net_length = 6.1;  // d_min 0.61, less the 0.01 slack: 0.6 passes
  EXPECT_TRUE(check_plan(scenario(), p).feasible);
}

TEST(Feasibility, Check4ClearanceToAnObstacle) {
  // Cells [1.1, 1.3] x [1.15, 1.25]: 0.15 m below the right robot's line. Closer than
  // 0.19 m wherever |dx| < sqrt(0.19^2 - 0.15^2) = 0.1166 m, i.e. x in (0.983, 1.417):
  // points 10..18 (x = 1.00..1.40), and point 9 through its 3/4 point at x = 0.9875.
  const Scenario s = scenario("{center: [1.2, 1.195], size: [0.2, 0.09]}");
  const FeasibilityReport r = check_plan(s, straight_plan());
  expect_only(r, 4, "clearance", "right");
  EXPECT_EQ(indices(r), range(9, 18));
  EXPECT_THAT(r.violations[0].detail, ::testing::HasSubstr("0.75 of the way from point 9"));
  EXPECT_THAT(r.violations[5].detail, ::testing::HasSubstr("is 0.1500 m from"));
}

TEST(Feasibility, Check4TheEdgeOfTheMapCounts) {
  Scenario s = scenario();
  Plan p = straight_plan();
  // Move the whole duo up so the left robot runs 0.18 m under the top edge (3.0 m); the start
  // and goal move along so that only clearance changes.
  for (auto* t : {&p.left, &p.right}) {
    for (auto& pt : *t) pt.y += 0.82;
  }
  s.start_left.y = s.goal_left.y = 2.82;
  s.start_right.y = s.goal_right.y = 2.22;
  s.objects[0].position.y() = 2.52;
  const FeasibilityReport r = check_plan(s, p);
  expect_only(r, 4, "clearance", "left");
  EXPECT_EQ(indices(r), range(0, kN - 1));
  EXPECT_THAT(r.violations[0].detail, ::testing::HasSubstr("the edge of the map"));
}

TEST(Feasibility, Check5RunningOverAnObject) {
  // An object at (3.0, 1.55): 0.15 m above the right robot's line; it needs 0.2254 m, so
  // points with |x - 3| < sqrt(0.2254^2 - 0.15^2) = 0.168 m fail: x = 2.85..3.15, 47..53.
  const Scenario s = scenario("", "{position: [3.0, 1.55]}");
  const FeasibilityReport r = check_plan(s, straight_plan());
  expect_only(r, 5, "objects", "right");
  EXPECT_EQ(indices(r), range(47, 53));
  EXPECT_THAT(r.violations[0].detail, ::testing::HasSubstr("objects[1]"));
}

TEST(Feasibility, Check6AnObjectNeverUnderTheNet) {
  // (2.0, 2.3) is 0.3 m above the left robot's line: clear of it, outside every chord.
  const Scenario s = scenario("", "{position: [2.0, 2.3]}");
  const FeasibilityReport r = check_plan(s, straight_plan());
  expect_only(r, 6, "gathering", std::nullopt);
  EXPECT_THAT(indices(r), ::testing::ElementsAre(1));  // the object's index
}

TEST(Feasibility, Check7AnObstacleInsideTheNet) {
  // Four cells, centres x = 2.975, 3.025 and y = 1.675, 1.725: between the robots, 0.25 m
  // from each. Step 49 spans x in [2.95, 3.0], step 50 [3.0, 3.05]: two cells each.
  const Scenario s = scenario("{center: [3.0, 1.7], size: [0.1, 0.1]}");
  const FeasibilityReport r = check_plan(s, straight_plan());
  expect_only(r, 7, "enclosure", std::nullopt);
  EXPECT_THAT(indices(r), ::testing::ElementsAre(49, 50));
  EXPECT_THAT(r.violations[0].detail, ::testing::HasSubstr("encloses 2 obstacle cells"));
}

TEST(Feasibility, Check8HeadingAgainstTheMotion) {
  Plan p = straight_plan();
  // Turn the left robot up to 0.4 rad and back, 0.1 rad a step: points 13..16 face 0.4 rad
  // off their motion along +x (> 0.35); 0.3 rad at 12 and 17 is within.
  const double ramp[] = {0.1, 0.2, 0.3, 0.4, 0.4, 0.4, 0.4, 0.3, 0.2, 0.1};
  for (int k = 0; k < 10; ++k) p.left[10 + k].phi = ramp[k];
  const FeasibilityReport r = check_plan(scenario(), p);
  expect_only(r, 8, "heading", "left");
  EXPECT_EQ(indices(r), range(13, 16));
}

TEST(Feasibility, Check8AllowsBackingUpAndIgnoresTinySteps) {
  Plan p = straight_plan();
  for (auto* t : {&p.left, &p.right}) {
    for (auto& pt : *t) pt.phi = std::numbers::pi;  // facing -x while moving +x
  }
  const FeasibilityReport r = check_plan(scenario(), p);
  for (const auto& v : r.violations) EXPECT_NE(v.check, FeasibilityCheck::kHeading) << v.detail;
  // A robot standing still may face anywhere.
  Plan still = straight_plan();
  for (int i = 0; i < kN; ++i) still.left[i] = {0.2 * i, 0.5 + 0.05 * i, 2.0, 0.0};
  for (int i = 30; i < kN; ++i) still.right[i].x = still.right[29].x + 0.0001 * (i - 29);
  for (int i = 30; i < kN; ++i) still.right[i].phi = std::min(1.5, 0.1 * (i - 29));
  const FeasibilityReport rs = check_plan(scenario(), still);
  for (const auto& v : rs.violations) EXPECT_NE(v.check, FeasibilityCheck::kHeading) << v.detail;
}

TEST(Feasibility, ReportsInCheckOrder) {
  Plan p = straight_plan();
  p.net_length = 0.55;
  p.left[20].x += 0.01;
  const FeasibilityReport r = check_plan(scenario(), p);
  ASSERT_GE(r.violations.size(), 2u);
  EXPECT_TRUE(
      std::is_sorted(r.violations.begin(), r.violations.end(),
                     [](const Violation& a, const Violation& b) { return a.check < b.check; }));
}

TEST(Feasibility, RefusesMalformedPlans) {
  Plan p = straight_plan();
  p.right.pop_back();
  EXPECT_THROW(check_plan(scenario(), p), std::invalid_argument);
  EXPECT_THROW(check_plan(scenario(), Plan{}), std::invalid_argument);
}

TEST(ConvexHull, OfTheChordOfOneStep) {
  const std::array<Vec2, 4> square = {Vec2(0, 1), Vec2(1, 1), Vec2(1, 0), Vec2(0, 0)};
  EXPECT_TRUE(in_convex_hull(Vec2(0.5, 0.5), square));
  EXPECT_TRUE(in_convex_hull(Vec2(1.0, 0.5), square)) << "the boundary counts";
  EXPECT_FALSE(in_convex_hull(Vec2(1.01, 0.5), square));
  // Crossed (the robots swapped sides): the hull is still the square.
  const std::array<Vec2, 4> bow = {Vec2(0, 1), Vec2(1, 0), Vec2(1, 1), Vec2(0, 0)};
  EXPECT_TRUE(in_convex_hull(Vec2(0.5, 0.9), bow));
  // Both robots standing still: the hull is the segment between them.
  const std::array<Vec2, 4> segment = {Vec2(0, 1), Vec2(0, 1), Vec2(0, 0), Vec2(0, 0)};
  EXPECT_TRUE(in_convex_hull(Vec2(0, 0.3), segment));
  EXPECT_FALSE(in_convex_hull(Vec2(0.01, 0.3), segment));
  EXPECT_FALSE(in_convex_hull(Vec2(0, 1.2), segment));
}

}  // namespace
}  // namespace duo::core
