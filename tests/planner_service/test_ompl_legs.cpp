// The OMPL leg planner (ompl_legs.hpp): clearance, the turning radius, reproducibility, and a
// leg with no path named; and the centerline built from OMPL legs.
#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <string>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/centerline.hpp"
#include "duo/planner/ompl_legs.hpp"

namespace duo::planner {
namespace {

// A 4 m x 3 m room with a 1.2 m x 1.6 m block in the middle of the bottom wall: a leg from the
// left to the right must go over it.
core::OccupancyGrid room() {
  core::OccupancyGrid g(80, 60, 0.05);
  g.paint_box(core::Vec2(2.0, 0.8), core::Vec2(1.2, 1.6));
  return g;
}

OmplLegOptions quick() {
  OmplLegOptions o;
  o.iterations = 800;
  return o;
}

TEST(OmplLeg, GoesRoundTheObstacleWithTheClearanceAndArrivesAlongTheHeading) {
  const core::DistanceField field(room());
  const OmplLegOptions o = quick();
  const OmplLeg leg = plan_ompl_leg(field, {0.5, 0.5, 0.0}, {3.5, 0.5, 0.0}, "the test leg", o);
  ASSERT_GE(leg.poses.size(), 2u);
  EXPECT_NEAR(leg.poses.front().x, 0.5, 1e-9);
  EXPECT_NEAR(leg.poses.front().phi, 0.0, 1e-9);
  EXPECT_LT((leg.poses.back().position() - core::Vec2(3.5, 0.5)).norm(), o.goal_tolerance + 1e-9);
  double highest = 0.0;
  for (const core::Pose2& p : leg.poses) {
    // Checked every half cell: at most a quarter cell below the minimum between checks.
    EXPECT_GE(field.distance(p.position()), o.clearance_min - 0.25 * 0.05 - 1e-9)
        << p.x << ", " << p.y;
    highest = std::max(highest, p.y);
  }
  EXPECT_GT(highest, 1.6 + o.clearance_min - 0.02);  // over the block, not through it
  EXPECT_GT(leg.length, 3.0);
  EXPECT_GE(leg.cost, leg.length - 1e-9);  // the penalty is at least 1 per metre
}

TEST(OmplLeg, NeverTurnsTighterThanTheTurningRadius) {
  const core::DistanceField field(room());
  OmplLegOptions o = quick();
  o.turning_radius = 0.5;
  const OmplLeg leg = plan_ompl_leg(field, {0.5, 0.5, 0.0}, {3.5, 0.5, 0.0}, "the test leg", o);
  // Heading change against arc length over every 10 cm: at most 1 / R, and no turn on the spot.
  double worst = 0.0;
  std::size_t lo = 0;
  double arc = 0.0, turn = 0.0;
  for (std::size_t k = 1; k < leg.poses.size(); ++k) {
    arc += (leg.poses[k].position() - leg.poses[k - 1].position()).norm();
    turn += std::abs(core::wrap_angle(leg.poses[k].phi - leg.poses[k - 1].phi));
    while (arc > 0.1 && lo + 1 < k) {
      arc -= (leg.poses[lo + 1].position() - leg.poses[lo].position()).norm();
      turn -= std::abs(core::wrap_angle(leg.poses[lo + 1].phi - leg.poses[lo].phi));
      ++lo;
    }
    if (arc > 0.05) worst = std::max(worst, turn / arc);
  }
  EXPECT_LE(worst, 1.0 / o.turning_radius * 1.02);
  EXPECT_GT(worst, 0.5 / o.turning_radius);  // it does turn (over the block)
}

TEST(OmplLeg, TheSameSeedGivesTheSamePathAlsoConcurrently) {
  const core::DistanceField field(room());
  const OmplLegOptions o = quick();
  auto plan = [&] { return plan_ompl_leg(field, {0.5, 0.5, 0.0}, {3.5, 0.5, 0.0}, "the leg", o); };
  const OmplLeg first = plan();
  auto other = std::async(std::launch::async, plan);
  const OmplLeg second = plan();
  const OmplLeg third = other.get();
  for (const OmplLeg* again : {&second, &third}) {
    ASSERT_EQ(again->poses.size(), first.poses.size());
    for (std::size_t k = 0; k < first.poses.size(); ++k) {
      EXPECT_EQ(again->poses[k].x, first.poses[k].x);
      EXPECT_EQ(again->poses[k].y, first.poses[k].y);
      EXPECT_EQ(again->poses[k].phi, first.poses[k].phi);
    }
  }
}

TEST(OmplLeg, AnUnreachableTargetIsANoPathErrorNamingTheLeg) {
  core::OccupancyGrid g = room();
  g.paint_box(core::Vec2(2.0, 1.5), core::Vec2(0.2, 3.0));  // a wall across the room
  const core::DistanceField field(g);
  try {
    plan_ompl_leg(field, {0.5, 0.5, 0.0}, {3.5, 0.5, 0.0}, "circle 4 to circle 5", quick());
    FAIL() << "expected NoPathError";
  } catch (const NoPathError& e) {
    EXPECT_NE(std::string(e.what()).find("circle 4 to circle 5"), std::string::npos) << e.what();
  }
}

TEST(OmplLegOptions, ValidateNamesTheField) {
  OmplLegOptions o;
  o.turning_radius = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("turning_radius"), std::string::npos);
  }
}

TEST(TurningRadius, InnerRobotForwardAndOuterWithinTheStepLimits) {
  // Half-width 0.3 m: 4/3 * 0.3 = 0.4 beats 0.05 / 0.1 - 0.3 = 0.2.
  EXPECT_NEAR(turning_radius_for(0.3, 0.05, 0.1), 0.4, 1e-12);
  // A narrow duo with tight turn limits: the outer robot's limit decides.
  EXPECT_NEAR(turning_radius_for(0.1, 0.05, 0.05), 0.9, 1e-12);
}

TEST(Centerline, OmplLegsStartAndEndAtTheMidpointsAlongTheirHeadings) {
  const core::Scenario s =
      core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/open-3.yaml");
  const core::DistanceField field(s.grid);
  CenterlineOptions o;
  o.legs = LegPlanner::kOmpl;
  o.ompl_iterations = 400;
  const Centerline c = build_centerline(s, field, o);
  const core::Vec2 start = 0.5 * (s.start_left.position() + s.start_right.position());
  const core::Vec2 goal = 0.5 * (s.goal_left.position() + s.goal_right.position());
  ASSERT_GE(c.polyline.size(), 3u);
  EXPECT_NEAR((c.polyline.front() - start).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.polyline.back() - goal).norm(), 0.0, 1e-12);
  // Leaves along the start heading and arrives along the goal heading.
  const core::Vec2 out = c.polyline[1] - c.polyline[0];
  const core::Vec2 in = c.polyline.back() - c.polyline[c.polyline.size() - 2];
  EXPECT_LT(std::abs(core::wrap_angle(std::atan2(out.y(), out.x()) - s.start_left.phi)), 0.1);
  EXPECT_LT(std::abs(core::wrap_angle(std::atan2(in.y(), in.x()) - s.goal_left.phi)), 0.1);
  EXPECT_EQ(c.visit_order.size(), s.circles.size());
}

}  // namespace
}  // namespace duo::planner
