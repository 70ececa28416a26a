// Stage 2 by dynamic programming: the span requirement of Eqs. 2-3, clearance from obstacles
// and circles, the chord, the separation band, what happens when a circle cannot be
// spanned, and headings from each robot's own motion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "duo/planner/offset_profile.hpp"
#include "test_room.hpp"

namespace duo::planner {
namespace {

using test_rooms::room;

// Heading east along y = 2 from x = 0.5 to 5.5, every centimetre.
std::vector<core::Pose2> straight_east() {
  std::vector<core::Pose2> line;
  for (int i = 0; i <= 500; ++i) line.push_back({0.5 + 0.01 * i, 2.0, 0.0});
  return line;
}

OffsetProfileOptions options() {
  OffsetProfileOptions o;
  o.separation_min = 0.45;
  o.separation_max = 1.4;
  o.robot_clearance = 0.21;
  return o;
}

TEST(OffsetProfile, FreeSpaceKeepsEquation1) {
  const auto line = straight_east();
  const auto p = plan_offsets(line, room(), {}, options());
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(p->left.size(), line.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_NEAR(p->left[i], 0.3, 1e-9) << i;
    EXPECT_NEAR(p->right[i], -0.3, 1e-9) << i;
  }
  EXPECT_TRUE(p->unspanned.empty());
}

TEST(OffsetProfile, SpansACircleAtItsClosestApproachAndStaysOutOfIt) {
  const auto line = straight_east();
  // Centred 0.2 m left of the line: the left robot must pass beyond it, 0.2 + 0.3 = 0.5 m.
  const core::Circle circle{core::Vec2(3.0, 2.2), 0.3, {0}};
  const auto p = plan_offsets(line, room(), {circle}, options());
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(p->unspanned.empty());
  const std::size_t at = 250;  // x = 3.0
  EXPECT_GT(p->left[at], 0.5);
  EXPECT_LT(p->right[at], 0.2);
  const DuoPath d = place_robots(line, {circle}, *p, 0.0, 0.0, 0.0, 0.0);
  for (const RobotPath* path : {&d.left, &d.right}) {
    for (const State& s : *path)
      EXPECT_GE((s.head<2>() - circle.center).norm(), circle.radius - 1e-9);
  }
  // The duo widens before the circle and narrows after it, not in one step.
  for (std::size_t i = 1; i < line.size(); ++i)
    EXPECT_LE(std::abs(p->left[i] - p->left[i - 1]), 0.02) << i;
  // Back to Eq. 1 well away from it.
  EXPECT_NEAR(p->left[30], 0.3, 1e-9);
  EXPECT_NEAR(p->left[480], 0.3, 1e-9);
}

TEST(OffsetProfile, RobotsAndChordKeepClearOfObstacles) {
  const auto line = straight_east();
  // A box whose edge is 0.45 m right of the line between x = 2.5 and 3.5: the right robot
  // (0.21 m of clearance) fits at -0.3 only if it moves in a little, to -0.24 at most.
  const core::DistanceField field = room({{core::Vec2(2.5, 1.0), core::Vec2(3.5, 1.55)}});
  const auto p = plan_offsets(line, field, {}, options());
  ASSERT_TRUE(p.has_value());
  for (std::size_t i = 0; i < line.size(); ++i) {
    const core::Vec2 c = line[i].position();
    EXPECT_GE(field.distance(c + core::Vec2(0, p->right[i])), 0.21 - 0.01) << i;
    EXPECT_GE(p->left[i] - p->right[i], 0.45 - 1e-9) << i;
    EXPECT_LE(p->left[i] - p->right[i], 1.4 + 1e-9) << i;
  }
}

TEST(OffsetProfile, ACircleThatCannotBeSpannedIsReportedNotForced) {
  const auto line = straight_east();
  // A circle 0.5 m left of the line with a wall right behind it: no robot fits beyond it.
  const core::Circle circle{core::Vec2(3.0, 2.5), 0.3, {0}};
  const core::DistanceField field = room({{core::Vec2(2.0, 2.85), core::Vec2(4.0, 4.0)}});
  const auto p = plan_offsets(line, field, {circle}, options());
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(p->unspanned.size(), 1u);
  EXPECT_EQ(p->unspanned[0], 0);
  // Both robots pass it on the near side.
  EXPECT_LT(p->left[250], 0.5 - 0.3);
}

TEST(OffsetProfile, WhereTheDuoCannotFitSideBySideTheProfileIsRelaxedAndSaysSo) {
  const auto line = straight_east();
  // A corridor 0.6 m wide around the line: two robots 0.45 m apart need 0.45 + 2 x 0.21.
  const core::DistanceField field = room(
      {{core::Vec2(2.0, 0.0), core::Vec2(4.0, 1.7)}, {core::Vec2(2.0, 2.3), core::Vec2(4.0, 4.0)}});
  const auto p = plan_offsets(line, field, {}, options());
  ASSERT_TRUE(p.has_value());
  EXPECT_GT(p->relaxed_spots, 0);
  // Outside the corridor the profile is still the free-space one.
  EXPECT_NEAR(p->left[20], 0.3, 1e-9);
  EXPECT_NEAR(p->right[480], -0.3, 1e-9);
}

TEST(OffsetProfile, RefusesBadOptions) {
  OffsetProfileOptions o = options();
  o.bin = 0.0;
  EXPECT_THROW(plan_offsets(straight_east(), room(), {}, o), std::invalid_argument);
  o = options();
  o.separation_max = 0.3;  // below separation_min
  EXPECT_THROW(plan_offsets(straight_east(), room(), {}, o), std::invalid_argument);
  EXPECT_THROW(plan_offsets({{0, 0, 0}}, room(), {}, options()), std::invalid_argument);
}

TEST(HeadingsFromMotion, ForwardsAlongTheTangentAndBacksUpThroughACusp) {
  // East 0.5 m, then straight back west 0.2 m (a cusp), then north 0.3 m.
  RobotPath p;
  for (int i = 0; i <= 50; ++i) p.emplace_back(0.01 * i, 0.0, 0.0);
  for (int i = 1; i <= 20; ++i) p.emplace_back(0.5 - 0.01 * i, 0.0, 0.0);
  for (int i = 1; i <= 30; ++i) p.emplace_back(0.3, 0.01 * i, 0.0);
  set_headings_from_motion(p, 0.0, std::numbers::pi / 2, 0.0);
  EXPECT_NEAR(p[10][2], 0.0, 1e-9);  // forwards east
  EXPECT_NEAR(p[60][2], 0.0, 1e-9);  // backing up west still faces east
  // Then it faces north (forwards) or south (backwards): the end heading decides, north.
  EXPECT_NEAR(p[90][2], std::numbers::pi / 2, 1e-9);
}

TEST(HeadingsFromMotion, TurnsRoundRatherThanReversingToTheEndWhenTheGoalSaysSo) {
  // East 0.5 m, then west 0.5 m, arriving facing west: the robot turns round at the cusp
  // instead of backing all the way (which would end facing east, pi off the goal).
  RobotPath p;
  for (int i = 0; i <= 50; ++i) p.emplace_back(0.01 * i, 0.0, 0.0);
  for (int i = 1; i <= 50; ++i) p.emplace_back(0.5 - 0.01 * i, 0.0, 0.0);
  set_headings_from_motion(p, 0.0, std::numbers::pi, 0.0);
  EXPECT_NEAR(p[20][2], 0.0, 1e-9);
  EXPECT_NEAR(std::abs(p[80][2]), std::numbers::pi, 1e-9);
  // Standing still keeps the heading.
  RobotPath still(5, State(1.0, 1.0, 0.0));
  set_headings_from_motion(still, 0.7, 0.0, 0.01);
  for (const State& s : still) EXPECT_DOUBLE_EQ(s[2], 0.7);
}

}  // namespace
}  // namespace duo::planner
