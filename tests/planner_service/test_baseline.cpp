// Stage 2: Eqs. 1-3 and Fig. 3 (the two outer candidates), the sign convention, the widening.
#include <gtest/gtest.h>

#include <cmath>

#include "duo/planner/baseline.hpp"

namespace duo::planner {
namespace {

TEST(BaselineOffsets, FreePointsUseEquation1WithLeftAtPlus90Degrees) {
  const core::Pose2 c{1.0, 1.0, M_PI / 2};  // heading north: left is west
  const BaselineOffsets o = baseline_offsets(c, 0.3, {}, 0.0);
  EXPECT_FALSE(o.on_circle);
  EXPECT_DOUBLE_EQ(o.left, 0.3);
  EXPECT_DOUBLE_EQ(o.right, -0.3);
  const DuoPath p = build_baseline({c, c}, {}, BaselineOptions{});
  EXPECT_NEAR(p.left[0].x(), 0.7, 1e-12);  // west of the centre
  EXPECT_NEAR(p.right[0].x(), 1.3, 1e-12);
  EXPECT_NEAR(p.left[0][2], M_PI / 2, 1e-12);
}

TEST(BaselineOffsets, CirclePointsTakeTheTwoOuterCandidates) {
  // Heading east at the origin; a circle of radius 0.5 centred 0.2 m to the left.
  const core::Pose2 c{0.0, 0.0, 0.0};
  const core::Circle circle{core::Vec2(0.0, 0.2), 0.5, {0}};
  const BaselineOffsets o = baseline_offsets(c, 0.3, {circle}, 0.0);
  EXPECT_TRUE(o.on_circle);
  // Candidates along the normal: P1, P2 = 0.2 +- 0.5 (Eqs. 2-3), P3, P4 = +-0.3 (Eq. 1).
  EXPECT_NEAR(o.left, 0.7, 1e-12);
  EXPECT_NEAR(o.right, -0.3, 1e-12);
  // Off the circle's axis: the chord of the normal line is shorter.
  const core::Pose2 c2{0.3, 0.0, 0.0};
  const BaselineOffsets o2 = baseline_offsets(c2, 0.3, {circle}, 0.0);
  EXPECT_NEAR(o2.left, 0.2 + std::sqrt(0.25 - 0.09), 1e-12);
  EXPECT_NEAR(o2.right, -0.3, 1e-12);
}

TEST(BaselineOffsets, FarCirclesAreIgnored) {
  const core::Circle circle{core::Vec2(0.0, 3.0), 0.5, {0}};  // on the normal line, but far
  const BaselineOffsets o = baseline_offsets({0, 0, 0}, 0.3, {circle}, 0.0);
  EXPECT_FALSE(o.on_circle);
}

TEST(Baseline, WidensGraduallyAndKeepsRobotsOutOfCircles) {
  std::vector<core::Pose2> line;
  for (int i = 0; i <= 100; ++i) line.push_back({0.04 * i, 0.0, 0.0});
  const core::Circle circle{core::Vec2(2.0, 0.0), 0.3, {0}};
  BaselineOptions o;
  const DuoPath p = build_baseline(line, {circle}, o);
  for (std::size_t i = 1; i < p.left.size(); ++i) {
    const double step = std::abs(p.left[i].y() - p.left[i - 1].y());
    EXPECT_LE(step, o.offset_slope * 0.04 + 1e-9) << "point " << i;
  }
  for (const auto* path : {&p.left, &p.right}) {
    for (const State& s : *path)
      EXPECT_GE((s.head<2>() - circle.center).norm(), circle.radius + o.circle_pad - 1e-9);
  }
  // At the circle the chord spans it.
  EXPECT_GE(p.left[50].y(), 0.3);
  EXPECT_LE(p.right[50].y(), -0.3);
}

TEST(Baseline, NarrowsSpansWiderThanTheNet) {
  BaselineOptions o;
  o.separation_max = 0.5;
  o.half_separation_start = o.half_separation_goal = 0.5;  // Eq. 1 alone would span 1.0 m
  const core::Circle circle{core::Vec2(0.0, 0.0), 0.2, {0}};
  const DuoPath p = build_baseline({{0, 0, 0}, {0, 0, 0}}, {circle}, o);
  EXPECT_LE((p.left[0].head<2>() - p.right[0].head<2>()).norm(), 0.5 + 1e-9);
  o.half_separation_start = -1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace duo::planner
