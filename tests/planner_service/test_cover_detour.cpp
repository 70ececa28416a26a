// Stage 2's cover detour: the chord passes over a circle the offsets could not span, the
// robots keep clear on the way and come back to their paths; unreachable circles are reported.
#include <gtest/gtest.h>

#include <cmath>

#include "duo/planner/cover_detour.hpp"
#include "test_room.hpp"

namespace duo::planner {
namespace {

using test_rooms::room;

// The duo driving east, 0.6 m apart about y = 1.2, every centimetre.
DuoPath duo_east() {
  DuoPath p;
  for (int i = 0; i <= 400; ++i) {
    p.left.emplace_back(1.0 + 0.01 * i, 1.5, 0.0);
    p.right.emplace_back(1.0 + 0.01 * i, 0.9, 0.0);
  }
  return p;
}

CoverDetourOptions options() {
  CoverDetourOptions o;
  o.robot_clearance = 0.215;
  o.separation_min = 0.45;
  o.separation_max = 1.42;
  return o;
}

double distance_to_segment(const core::Vec2& c, const core::Vec2& a, const core::Vec2& b) {
  const double t = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - c).norm();
}

TEST(CoverDetour, TheChordPassesOverTheCircleAndBothRobotsComeBack) {
  DuoPath p = duo_east();
  const DuoPath before = p;
  // A circle north of the duo's path, out of the chord's reach as it drives by.
  const std::vector<core::Circle> circles{{core::Vec2(3.0, 2.3), 0.245, {0}}};
  const CoverDetours d = insert_cover_detours(p, {0}, circles, room(), options());
  ASSERT_TRUE(d.missed.empty());
  ASSERT_EQ(d.tips.size(), 1u);
  ASSERT_EQ(p.left.size(), p.right.size());
  ASSERT_GT(p.left.size(), before.left.size());
  const std::size_t tip = d.tips[0];
  // At the tip the chord runs through the centre, the left robot still on the left.
  EXPECT_LT(distance_to_segment(circles[0].center, p.left[tip].head<2>(), p.right[tip].head<2>()),
            1e-3);
  const double sep = (p.left[tip].head<2>() - p.right[tip].head<2>()).norm();
  EXPECT_GE(sep, 0.45 - 1e-9);
  EXPECT_LE(sep, 1.42 + 1e-9);
  // The robots never stand on the circle, move continuously, and end where they did.
  for (const RobotPath* r : {&p.left, &p.right}) {
    for (std::size_t i = 0; i < r->size(); ++i) {
      EXPECT_GE(((*r)[i].head<2>() - circles[0].center).norm(), 0.245 - 1e-9) << i;
      if (i > 0) {
        EXPECT_LT(((*r)[i].head<2>() - (*r)[i - 1].head<2>()).norm(), 0.05) << i;
      }
    }
  }
  EXPECT_EQ(p.left.back(), before.left.back());
  EXPECT_EQ(p.right.back(), before.right.back());
}

TEST(CoverDetour, KeepsClearOfObstaclesOnTheWay) {
  DuoPath p = duo_east();
  const std::vector<core::Circle> circles{{core::Vec2(3.0, 2.3), 0.245, {0}}};
  // A wall between the path and the circle with a gap at its west end.
  const core::DistanceField field = room({{core::Vec2(2.2, 1.85), core::Vec2(5.0, 1.95)}});
  const CoverDetours d = insert_cover_detours(p, {0}, circles, field, options());
  ASSERT_TRUE(d.missed.empty());
  for (const RobotPath* r : {&p.left, &p.right}) {
    for (const State& s : *r) EXPECT_GE(field.distance(s.head<2>()), 0.215 - 0.01);
  }
}

TEST(CoverDetour, ACircleNoRobotCanReachIsReportedAndThePathLeftAlone) {
  DuoPath p = duo_east();
  const DuoPath before = p;
  const std::vector<core::Circle> circles{{core::Vec2(3.0, 3.0), 0.245, {0}}};
  // Boxed in: walls round the circle leave no room for a robot anywhere next to it.
  const core::DistanceField field = room({{core::Vec2(2.3, 2.3), core::Vec2(3.7, 2.4)},
                                          {core::Vec2(2.3, 3.6), core::Vec2(3.7, 3.7)},
                                          {core::Vec2(2.3, 2.3), core::Vec2(2.4, 3.7)},
                                          {core::Vec2(3.6, 2.3), core::Vec2(3.7, 3.7)}});
  const CoverDetours d = insert_cover_detours(p, {0}, circles, field, options());
  ASSERT_EQ(d.missed, std::vector<int>{0});
  EXPECT_TRUE(d.tips.empty());
  EXPECT_EQ(p.left, before.left);
}

TEST(CoverDetour, RefusesBadInput) {
  DuoPath p = duo_east();
  CoverDetourOptions o = options();
  o.separation_max = 0.1;
  EXPECT_THROW(insert_cover_detours(p, {}, {}, room(), o), std::invalid_argument);
  p.right.pop_back();
  EXPECT_THROW(insert_cover_detours(p, {}, {}, room(), options()), std::invalid_argument);
}

}  // namespace
}  // namespace duo::planner
