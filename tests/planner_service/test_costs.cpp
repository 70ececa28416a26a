// The cost families of Eqs. 4-9: values against the printed formulas, derivatives against
// finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "duo/planner/costs/distance.hpp"
#include "duo/planner/costs/expansion.hpp"
#include "duo/planner/costs/obstacle.hpp"
#include "duo/planner/costs/smoothness.hpp"
#include "fd_check.hpp"

namespace duo::planner {
namespace {

RobotPath random_path(int n, unsigned seed) {
  std::mt19937 rng{seed};
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  RobotPath p;
  for (int i = 0; i < n; ++i)
    p.emplace_back(1.0 + 0.04 * i + u(rng), 1.0 + u(rng), 0.3 * u(rng) * 10);
  return p;
}

TEST(SmoothnessCost, IsSumOfSquaredSecondDifferences) {
  RobotPath p = {State(0, 0, 0), State(1, 0, 0.1), State(3, 1, 0.4)};
  // acc = (0 - 2 + 3, 0 - 0 + 1, 0 - 0.2 + 0.4) = (1, 1, 0.2)
  EXPECT_NEAR(smoothness_cost(p, {110, 110, 1}), 110 + 110 + 0.04, 1e-12);
}

TEST(SmoothnessCost, DerivativesMatchFiniteDifferences) {
  const RobotPath p = random_path(5, 1);
  for (int i = 1; i <= 3; ++i) {
    test::expect_derivatives_match(
        [&](const RobotPath& q) {
          return smoothness_term(q, i, {110, 110, 1});
        },
        p);
  }
}

TEST(DistanceCost, ExactValueIsEquation4) {
  RobotPath p = {State(0, 0, 0), State(0.03, 0.04, 0.1)};
  EXPECT_NEAR(distance_cost(p, {300, 10, 1e-3}), 300 * 0.05 + 10 * 0.1, 1e-12);
  // The heading change is wrapped: 3.1 to -3.1 is a turn of 2 pi - 6.2.
  RobotPath q = {State(0, 0, 3.1), State(0, 0, -3.1)};
  EXPECT_NEAR(distance_cost(q, {300, 10, 1e-3}), 10 * (2 * std::numbers::pi - 6.2), 1e-12);
}

TEST(DistanceCost, SmoothedTermIsWithinEpsilonAndDifferentiable) {
  const RobotPath p = random_path(4, 2);
  const DistanceWeights w{300, 10, 1e-3};
  for (int i = 0; i < 3; ++i) {
    const double exact = w.t1 * (p[i + 1].head<2>() - p[i].head<2>()).norm() +
                         w.t2 * std::abs(p[i + 1][2] - p[i][2]);
    EXPECT_NEAR(distance_term(p, i, w).value, exact, (w.t1 + w.t2) * w.smoothing);
    test::expect_derivatives_match([&](const RobotPath& q) { return distance_term(q, i, w); }, p,
                                   1e-5, 1e-7);
  }
  // Standing still: finite, zero gradient.
  RobotPath still = {State(1, 1, 0), State(1, 1, 0)};
  const LocalTerm t = distance_term(still, 0, w);
  EXPECT_NEAR(t.value, 0.0, 1e-12);
  EXPECT_NEAR(t.gradient.norm(), 0.0, 1e-12);
  EXPECT_TRUE(t.hessian.allFinite());
}

TEST(ObjectPotential, IsEquation6AndVanishesAtTheRim) {
  EXPECT_DOUBLE_EQ(object_potential(0.3, 0.25, 1e7).value, 0.0);
  EXPECT_NEAR(object_potential(0.2, 0.25, 1e7).value, 0.5 * 1e7 * std::pow(1 / 0.2 - 1 / 0.25, 2),
              1e-6);
  const Scalar1 rim = object_potential(0.25 - 1e-12, 0.25, 1e7);
  EXPECT_NEAR(rim.value, 0.0, 1e-9);
  EXPECT_NEAR(rim.d1, 0.0, 1e-2);  // vs K2 / r^3 ~ 6e8 deep inside
}

TEST(ObjectPotential, DerivativesMatchFiniteDifferences) {
  const core::Circle c{core::Vec2(1.1, 1.05), 0.25, {0}};
  const RobotPath p = {State(1.0, 0.9, 0.0)};
  ASSERT_LT((p[0].head<2>() - c.center).norm(), c.radius);
  test::expect_derivatives_match([&](const RobotPath& q) { return object_term(q, 0, c, 1e7); }, p,
                                 1e-5, 1e-8);
}

ExpansionParams params(core::ExpansionCost mode) {
  ExpansionParams p;
  p.mode = mode;
  p.d_max = 1.45;
  p.d_min = 0.42;
  p.d_rest = 2 * 1.45 / std::numbers::pi;
  return p;
}

TEST(ExpansionCost, UShapeFollowsEquation8WithTheSignFixed) {
  const ExpansionCostFunction f(params(core::ExpansionCost::kUShape));
  const ExpansionParams& p = f.params();
  const double g1 = std::numbers::pi / (2 * (p.d_rest - p.d_min));
  const double d1 = 0.6;
  EXPECT_NEAR(f.reported(d1), p.kd1 * std::pow(std::tan(g1 * d1 - g1 * p.d_rest), 2), 1e-9);
  const double d2 = 1.2;
  const double e = d2 - p.d_rest;
  EXPECT_NEAR(f.reported(d2), p.kd2 * e * e + e * e / std::pow(d2 - p.d_max, 2), 1e-9);
  EXPECT_NEAR(f.reported(p.d_rest), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.reported(0.3), p.K3);
  EXPECT_DOUBLE_EQ(f.reported(1.5), p.K3);
  // A U: grows toward both ends of the band.
  EXPECT_GT(f.reported(1.44), f.reported(1.3));
  EXPECT_GT(f.reported(0.43), f.reported(0.5));
}

TEST(ExpansionCost, SmoothVersionIsC1AndDifferentiableEverywhere) {
  for (auto mode :
       {core::ExpansionCost::kUShape, core::ExpansionCost::kFixed, core::ExpansionCost::kNone}) {
    const ExpansionCostFunction f(params(mode));
    for (double d = 0.2; d < 1.8; d += 0.0137) {
      const double h = 1e-6;
      const Scalar1 v = f.smooth(d);
      ASSERT_TRUE(std::isfinite(v.value) && std::isfinite(v.d1) && std::isfinite(v.d2)) << d;
      EXPECT_NEAR(v.d1, (f.smooth(d + h).value - f.smooth(d - h).value) / (2 * h),
                  1e-4 * std::max(1.0, std::abs(v.d1)))
          << "d = " << d;
      EXPECT_NEAR(v.d2, (f.smooth(d + h).d1 - f.smooth(d - h).d1) / (2 * h),
                  1e-3 * std::max(1.0, std::abs(v.d2)))
          << "d = " << d;
    }
  }
}

TEST(ExpansionCost, BaselinesHaveTheirOwnShapeAndBounds) {
  const ExpansionCostFunction none(params(core::ExpansionCost::kNone));
  EXPECT_DOUBLE_EQ(none.reported(1.0), 0.0);
  EXPECT_DOUBLE_EQ(none.lower_bound(), 0.42);
  EXPECT_TRUE(std::isinf(none.upper_bound()));
  const ExpansionCostFunction fixed(params(core::ExpansionCost::kFixed));
  EXPECT_NEAR(fixed.reported(fixed.params().d_rest + 0.01), 1e7 * 1e-4, 1e-6);
  EXPECT_DOUBLE_EQ(fixed.upper_bound(), 1.45);
}

TEST(ExpansionCost, TermDerivativesMatchFiniteDifferences) {
  const ExpansionCostFunction f(params(core::ExpansionCost::kUShape));
  const RobotPath other = {State(1.0, 1.0, 0.0)};
  for (double d : {0.45, 0.7, 1.1, 1.43}) {
    const RobotPath p = {State(1.0 + 0.6 * d, 1.0 + 0.8 * d, 0.2)};
    test::expect_derivatives_match([&](const RobotPath& q) { return f.term(q, other, 0); }, p, 1e-5,
                                   1e-7);
  }
}

TEST(ExpansionCost, RefusesAnEmptyBand) {
  ExpansionParams p = params(core::ExpansionCost::kUShape);
  p.d_rest = 0.4;  // below d_min
  EXPECT_THROW(ExpansionCostFunction{p}, std::invalid_argument);
}

}  // namespace
}  // namespace duo::planner
