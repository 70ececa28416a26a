// The constraint families of a half-step: values by hand, derivatives against finite
// differences.
#include <gtest/gtest.h>

#include <cmath>

#include "duo/core/distance_field.hpp"
#include "duo/planner/constraints.hpp"
#include "fd_check.hpp"

namespace duo::planner {
namespace {

TEST(StepConstraints, ValuesAndDerivatives) {
  const RobotPath p = {State(0, 0, 0.1), State(0.03, 0.04, 0.25)};
  EXPECT_NEAR(step_length_sq_term(p, 0).value, 0.0025, 1e-15);
  EXPECT_NEAR(turn_term(p, 0).value, 0.15, 1e-15);
  test::expect_derivatives_match([](const RobotPath& q) { return step_length_sq_term(q, 0); }, p);
  test::expect_derivatives_match([](const RobotPath& q) { return turn_term(q, 0); }, p);
}

TEST(HeadingConstraint, AcceptsForwardAndBackwardRefusesSideways) {
  const double s = std::sin(0.3);
  const RobotPath forward = {State(0, 0, 0.2),
                             State(0.05 * std::cos(0.2), 0.05 * std::sin(0.2), 0.2)};
  EXPECT_LE(heading_term(forward, 0, s).value, 0.0);
  const RobotPath backward = {State(0, 0, 0.2),
                              State(-0.05 * std::cos(0.2), -0.05 * std::sin(0.2), 0.2)};
  EXPECT_LE(heading_term(backward, 0, s).value, 0.0);
  const RobotPath sideways = {State(0, 0, 0.0), State(0.0, 0.05, 0.0)};
  EXPECT_GT(heading_term(sideways, 0, s).value, 0.0);
  // The boundary is at exactly theta off the heading.
  const RobotPath edge = {State(0, 0, 0.0), State(0.05 * std::cos(0.3), 0.05 * std::sin(0.3), 0.0)};
  EXPECT_NEAR(heading_term(edge, 0, s).value, 0.0, 1e-15);
  const RobotPath some = {State(0.1, 0.2, 0.7), State(0.13, 0.21, 0.75)};
  test::expect_derivatives_match([&](const RobotPath& q) { return heading_term(q, 0, s); }, some);
}

TEST(SeparationAndObjectConstraints, ValuesAndDerivatives) {
  const RobotPath p = {State(1.0, 2.0, 0.0)};
  const RobotPath other = {State(1.3, 2.4, 0.0)};
  EXPECT_NEAR(separation_term(p, other, 0).value, 0.5, 1e-15);
  test::expect_derivatives_match([&](const RobotPath& q) { return separation_term(q, other, 0); },
                                 p);
  EXPECT_NEAR(object_clearance_sq_term(p, 0, core::Vec2(1.0, 2.5)).value, 0.25, 1e-15);
  test::expect_derivatives_match(
      [&](const RobotPath& q) { return object_clearance_sq_term(q, 0, core::Vec2(1.2, 2.5)); }, p);
}

TEST(CoverageConstraint, ZeroOnTheChordAndPositiveBetweenTheRobots) {
  const RobotPath left = {State(0.0, 1.0, 0.0)};
  const RobotPath right = {State(0.0, -1.0, 0.0)};
  const core::Vec2 on(0.0, 0.2), off(0.1, 0.2), outside(0.0, 1.5);
  EXPECT_NEAR(coverage_value(left, right, 0, 0, on), 0.0, 1e-15);
  EXPECT_GT(std::abs(coverage_value(left, right, 0, 0, off)), 0.1);
  EXPECT_GT(coverage_value(left, right, 0, 1, on), 0.0);
  EXPECT_GT(coverage_value(left, right, 0, 2, on), 0.0);
  EXPECT_LT(coverage_value(left, right, 0, 1, outside), 0.0);  // beyond the left robot
  const RobotPath l2 = {State(0.1, 1.0, 0.3)}, r2 = {State(-0.2, -0.8, 0.1)};
  for (int part = 0; part < 3; ++part) {
    test::expect_derivatives_match(
        [&](const RobotPath& q) { return coverage_term(q, r2, true, 0, part, off); }, l2);
    test::expect_derivatives_match(
        [&](const RobotPath& q) { return coverage_term(q, l2, false, 0, part, off); }, r2);
    EXPECT_NEAR(coverage_term(l2, r2, true, 0, part, off).value,
                coverage_value(l2, r2, 0, part, off), 1e-15);
  }
}

TEST(FieldConstraints, ClearanceAndChordFollowTheDistanceField) {
  core::OccupancyGrid grid(40, 40, 0.05);
  grid.paint_box(core::Vec2(1.0, 1.0), core::Vec2(0.4, 0.4));
  const core::DistanceField field(grid);
  const RobotPath p = {State(0.412, 0.533, 0.0)};
  const RobotPath other = {State(1.613, 0.487, 0.0)};
  EXPECT_NEAR(clearance_term(p, 0, field).value, field.distance(core::Vec2(0.412, 0.533)), 1e-15);
  test::expect_derivatives_match([&](const RobotPath& q) { return clearance_term(q, 0, field); }, p,
                                 1e-4, 1e-6);
  const double tau = 0.37;
  const core::Vec2 s = (1 - tau) * p[0].head<2>() + tau * other[0].head<2>();
  EXPECT_NEAR(chord_clearance_term(p, other, 0, tau, field).value, field.distance(s), 1e-15);
  test::expect_derivatives_match(
      [&](const RobotPath& q) { return chord_clearance_term(q, other, 0, tau, field); }, p, 1e-4,
      1e-6);
}

}  // namespace
}  // namespace duo::planner
