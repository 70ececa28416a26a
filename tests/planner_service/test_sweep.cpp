// The net's carry model (sweep.hpp): a duo side by side, 1 m apart, facing +x, on a 1.45 m
// net hanging 0.205 m behind each robot; the object at (1, 0), between them.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "duo/core/feasibility.hpp"
#include "duo/planner/sweep.hpp"

namespace duo::planner {
namespace {

const NetGeometry kNet{1.45, -0.205};
const core::Vec2 kObject(1.0, 0.0);

// The robots' x along the path, in 5 cm steps between the given turning points.
DuoPath drive(std::initializer_list<double> stops) {
  std::vector<double> x;
  const std::vector<double> s(stops);
  x.push_back(s.front());
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double step = s[k] > s[k - 1] ? 0.05 : -0.05;
    const int n = static_cast<int>(std::lround((s[k] - s[k - 1]) / step));
    for (int i = 1; i <= n; ++i) x.push_back(s[k - 1] + i * step);
  }
  DuoPath p;
  for (double xi : x) {
    p.left.emplace_back(xi, 0.5, 0.0);
    p.right.emplace_back(xi, -0.5, 0.0);
  }
  return p;
}

TEST(NetOpening, HangsBehindEachRobotAlongItsHeading) {
  DuoPath p = drive({0.0});
  p.right[0][2] = 3.14159265358979;  // backing up: its back edge faces +x
  const auto [L, R] = net_opening(p, 0, kNet);
  EXPECT_NEAR(L.x(), -0.205, 1e-12);
  EXPECT_NEAR(L.y(), 0.5, 1e-12);
  EXPECT_NEAR(R.x(), 0.205, 1e-12);
}

TEST(CarriedObject, SweptForwardsItIsCaughtWhereTheOpeningPassesAndBroughtToTheGoal) {
  const CarriedObject c = carry_object(drive({0.0, 2.5}), kObject, kNet);
  EXPECT_TRUE(c.gathered);
  EXPECT_EQ(c.caught, 25);  // the anchors at 1.045 m, the robots 0.25 m past the object
  EXPECT_EQ(c.escape, -1);
  // The belly hangs sqrt(0.725^2 - 0.5^2) = 0.525 m deep; the object rides at 0.8 of it.
  const double depth = 0.8 * std::sqrt(0.725 * 0.725 - 0.25);
  EXPECT_NEAR(c.position.x(), 2.5 - 0.205 - depth, 1e-9);  // at the goal
  EXPECT_NEAR(c.position.y(), 0.0, 1e-12);
}

TEST(CarriedObject, ARobotsChordThatTouchesItAndBacksOffGathersNothing) {
  const DuoPath p = drive({0.0, 1.1, 0.5});
  // plan.md's check 6 sees the robots' chord pass over the object...
  bool under_the_chord = false;
  for (std::size_t k = 0; k + 1 < p.left.size(); ++k) {
    under_the_chord |=
        core::in_convex_hull(kObject, {p.left[k].head<2>(), p.left[k + 1].head<2>(),
                                       p.right[k + 1].head<2>(), p.right[k].head<2>()});
  }
  EXPECT_TRUE(under_the_chord);
  // ...but the net hangs 0.205 m behind: its opening stops 0.1 m short of it.
  const CarriedObject c = carry_object(p, kObject, kNet);
  EXPECT_FALSE(c.gathered);
  EXPECT_EQ(c.caught, -1);
}

TEST(CarriedObject, KeepsItThroughAReversalShorterThanItsPlaceInTheBelly) {
  // Caught, 0.395 m into the belly, then back 0.3 m and on to the goal.
  EXPECT_TRUE(carry_object(drive({0.0, 1.6, 1.3, 2.5}), kObject, kNet).gathered);
}

TEST(CarriedObject, LosesItToALongerReversalAndLeavesItWhereItWas) {
  const DuoPath p = drive({0.0, 1.6, 1.0});
  const CarriedObject c = carry_object(p, kObject, kNet);
  EXPECT_FALSE(c.gathered);
  EXPECT_EQ(c.caught, 25);
  EXPECT_EQ(c.escape, 40);  // the robots at 1.2 m, the anchors at 0.995 m: in front of it
  EXPECT_EQ(c.position, kObject);
}

TEST(CarriedObject, OncePulledItRidesTheBellyBackwardsNoFartherThanItsDepth) {
  // Pulled along to x = 2.5, then the duo backs up 0.5 m: more than its 0.42 m in the belly.
  const CarriedObject lost = carry_object(drive({0.0, 2.5, 2.0}), kObject, kNet);
  EXPECT_FALSE(lost.gathered);
  EXPECT_GT(lost.position.x(), 1.8);  // it was carried 0.8 m before it was let out
  EXPECT_TRUE(carry_object(drive({0.0, 2.5, 2.2, 3.0}), kObject, kNet).gathered);
}

TEST(CarriedObject, AnOpeningThatComesBackOverItCanCatchItAgain) {
  const CarriedObject c = carry_object(drive({0.0, 1.6, 0.5, 2.5}), kObject, kNet);
  EXPECT_TRUE(c.gathered);
  EXPECT_EQ(c.escape, 40);
  EXPECT_GT(c.caught, 40);
}

TEST(ObjectsNotGathered, NamesTheObjectsAPlansNetLeavesBehind) {
  core::Scenario s;
  s.objects = {core::ObjectSpec{}, core::ObjectSpec{}, core::ObjectSpec{}};
  s.objects[0].position = kObject;
  s.objects[1].position = core::Vec2(1.0, 2.0);  // beside the path: never under the net
  s.objects[2].position = core::Vec2(2.6, 0.0);  // the opening stops short of it
  s.net_anchor_back = kNet.anchor_back;
  const DuoPath path = drive({0.0, 2.7});
  core::Plan plan;
  plan.net_length = kNet.length;
  for (std::size_t k = 0; k < path.left.size(); ++k) {
    plan.left.push_back({0.2 * k, path.left[k][0], path.left[k][1], path.left[k][2]});
    plan.right.push_back({0.2 * k, path.right[k][0], path.right[k][1], path.right[k][2]});
  }
  const std::vector<LostObject> lost = objects_not_gathered(s, plan);
  ASSERT_EQ(lost.size(), 2u);
  EXPECT_EQ(lost[0].object, 1u);
  EXPECT_EQ(lost[0].caught, -1);
  EXPECT_EQ(lost[1].object, 2u);
  EXPECT_EQ(objects_not_gathered(s, path, kNet.length).size(), 2u);
  EXPECT_TRUE(objects_not_gathered(s, core::Plan{}).empty()) << "an error plan has no path";
}

}  // namespace
}  // namespace duo::planner
