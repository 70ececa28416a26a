// The distance field against brute force, and its gradient against finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "duo/core/distance_field.hpp"

namespace duo::core {
namespace {

// Distance from p to the closed square of cell (ix, iy).
double distance_to_cell(const OccupancyGrid& g, const Vec2& p, int ix, int iy) {
  const Vec2 lo = g.origin() + g.resolution() * Vec2(ix, iy);
  const Vec2 hi = lo + Vec2::Constant(g.resolution());
  const Vec2 nearest = p.cwiseMax(lo).cwiseMin(hi);
  return (p - nearest).norm();
}

// The definition, by brute force: outside the map counts as obstacle.
double brute_force_signed_distance(const OccupancyGrid& g, const Vec2& p) {
  const Vec2 lo = g.origin();
  const Vec2 hi = g.origin() + g.size_m();
  const bool inside_map = p.x() > lo.x() && p.y() > lo.y() && p.x() < hi.x() && p.y() < hi.y();
  double to_obstacle = std::numeric_limits<double>::infinity();
  double to_free = std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const double d = distance_to_cell(g, p, ix, iy);
      (g.occupied(ix, iy) ? to_obstacle : to_free) =
          std::min(g.occupied(ix, iy) ? to_obstacle : to_free, d);
    }
  }
  if (inside_map) {
    const double to_edge =
        std::min({p.x() - lo.x(), p.y() - lo.y(), hi.x() - p.x(), hi.y() - p.y()});
    to_obstacle = std::min(to_obstacle, to_edge);
  } else {
    to_obstacle = 0;
  }
  return to_obstacle > 0 ? to_obstacle : -to_free;
}

OccupancyGrid test_grid() {
  OccupancyGrid g(40, 30, 0.05, Vec2(-0.3, 0.2));
  g.paint_box(Vec2(0.4, 0.9), Vec2(0.3, 0.2));
  g.paint_box(Vec2(1.2, 0.6), Vec2(0.1, 0.5));
  g.set_occupied(25, 20, true);  // a lone cell
  g.set_occupied(5, 25, true);
  g.set_occupied(6, 26, true);  // touching diagonally
  return g;
}

TEST(SquaredDistanceTransform, MatchesBruteForceOnRandomFeatures) {
  std::mt19937 rng{7};
  std::bernoulli_distribution feature(0.05);
  const int nx = 23, ny = 17;
  std::vector<double> f(nx * ny);
  std::vector<std::pair<int, int>> features;
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const bool is = feature(rng);
      f[y * nx + x] = is ? 0 : 1e20;
      if (is) features.emplace_back(x, y);
    }
  }
  ASSERT_FALSE(features.empty());
  squared_distance_transform(f, nx, ny);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      double best = std::numeric_limits<double>::infinity();
      for (auto [fx, fy] : features)
        best = std::min(best, double((x - fx) * (x - fx) + (y - fy) * (y - fy)));
      EXPECT_DOUBLE_EQ(f[y * nx + x], best) << "at " << x << "," << y;
    }
  }
}

TEST(SquaredDistanceTransform, RefusesMismatchedSize) {
  std::vector<double> f(5);
  EXPECT_THROW(squared_distance_transform(f, 2, 3), std::invalid_argument);
}

TEST(DistanceField, IsExactAtEveryLatticeNode) {
  const OccupancyGrid g = test_grid();
  const DistanceField df(g);
  EXPECT_DOUBLE_EQ(df.spacing(), 0.025);
  for (int b = 0; b < df.nodes_y(); ++b) {
    for (int a = 0; a < df.nodes_x(); ++a) {
      const Vec2 p = df.lattice_origin() + df.spacing() * Vec2(a, b);
      ASSERT_NEAR(df.node(a, b), brute_force_signed_distance(g, p), 1e-12) << a << "," << b;
      ASSERT_NEAR(df.distance(p), df.node(a, b), 1e-12) << "interpolation passes the nodes";
    }
  }
}

TEST(DistanceField, StaysCloseToTheTrueDistanceBetweenNodes) {
  const OccupancyGrid g = test_grid();
  const DistanceField df(g);
  std::mt19937 rng{11};
  std::uniform_real_distribution<double> ux(-0.4, 1.8), uy(0.1, 1.8);
  double worst = 0;
  for (int n = 0; n < 3000; ++n) {
    const Vec2 p(ux(rng), uy(rng));
    worst = std::max(worst, std::abs(df.distance(p) - brute_force_signed_distance(g, p)));
  }
  // Interpolating across a kink (a corner, a medial axis) costs a fraction of the spacing.
  EXPECT_LT(worst, 0.4 * df.spacing());
}

TEST(DistanceField, SignsFreeSpacePositiveAndObstaclesNegative) {
  OccupancyGrid g(20, 20, 0.1);
  g.paint_box(Vec2(1.0, 1.0), Vec2(0.4, 0.4));  // cells 8..11 in x and y
  const DistanceField df(g);
  EXPECT_NEAR(df.distance(Vec2(0.5, 1.0)), 0.3, 1e-9);    // 0.3 m left of the box
  EXPECT_NEAR(df.distance(Vec2(1.0, 1.0)), -0.2, 1e-9);   // its centre, 0.2 m deep
  EXPECT_NEAR(df.distance(Vec2(0.05, 1.0)), 0.05, 1e-9);  // 5 cm from the map's edge
  EXPECT_LT(df.distance(Vec2(-0.2, 1.0)), 0);             // outside the map
  EXPECT_LT(df.distance(Vec2(-5.0, 1.0)), df.distance(Vec2(-1.0, 1.0)));  // and falling
}

TEST(DistanceField, GradientMatchesFiniteDifferences) {
  const OccupancyGrid g = test_grid();
  const DistanceField df(g);
  std::mt19937 rng{3};
  std::uniform_real_distribution<double> ux(-0.6, 2.0), uy(-0.1, 2.0);
  const double e = 1e-6;
  for (int n = 0; n < 2000; ++n) {
    const Vec2 p(ux(rng), uy(rng));
    Vec2 grad;
    const double value = df.distance(p, &grad);
    EXPECT_DOUBLE_EQ(value, df.distance(p));
    const double gx = (df.distance(p + Vec2(e, 0)) - df.distance(p - Vec2(e, 0))) / (2 * e);
    const double gy = (df.distance(p + Vec2(0, e)) - df.distance(p - Vec2(0, e))) / (2 * e);
    EXPECT_NEAR(grad.x(), gx, 1e-5) << p.transpose();
    EXPECT_NEAR(grad.y(), gy, 1e-5) << p.transpose();
  }
}

TEST(DistanceField, GradientIsContinuousAcrossNodeLines) {
  const OccupancyGrid g = test_grid();
  const DistanceField df(g);
  // Straddle a lattice line: C1 means both sides agree on the gradient.
  for (int a = 3; a < df.nodes_x() - 3; a += 7) {
    const double x = df.lattice_origin().x() + a * df.spacing();
    for (double y : {0.33, 0.71, 1.12}) {
      Vec2 left, right;
      df.distance(Vec2(x - 1e-9, y), &left);
      df.distance(Vec2(x + 1e-9, y), &right);
      EXPECT_NEAR(left.x(), right.x(), 1e-5);
      EXPECT_NEAR(left.y(), right.y(), 1e-5);
    }
  }
}

TEST(DistanceField, AllFreeAndAllOccupiedMapsStayFinite) {
  OccupancyGrid free_map(10, 10, 0.1);
  const DistanceField free_df(free_map);
  EXPECT_NEAR(free_df.distance(Vec2(0.5, 0.5)), 0.5, 1e-9);
  OccupancyGrid full(6, 6, 0.1);
  full.paint_box(Vec2(0.3, 0.3), Vec2(1.0, 1.0));
  const DistanceField full_df(full);
  const double d = full_df.distance(Vec2(0.3, 0.3));
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_LT(d, 0);
}

TEST(DistanceField, RefusesAnEmptyGridAndUnbuiltQueries) {
  EXPECT_THROW(DistanceField(OccupancyGrid{}), std::invalid_argument);
  const DistanceField unbuilt;
  EXPECT_THROW(unbuilt.distance(Vec2::Zero()), std::logic_error);
}

}  // namespace
}  // namespace duo::core
