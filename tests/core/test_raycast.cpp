#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "duo/core/raycast.hpp"

namespace {

using duo::core::cast_ray;
using duo::core::cast_ray_to_circle;
using duo::core::OccupancyGrid;
using duo::core::Vec2;
constexpr double kPi = std::numbers::pi;

// A 4 m x 3 m room of 5 cm cells, free inside; its border is the map's outside.
OccupancyGrid room() { return OccupancyGrid(80, 60, 0.05, Vec2(-1.0, -0.5)); }

TEST(CastRay, HitsTheMapBorderAtItsExactDistance) {
  const auto grid = room();
  const Vec2 from(0.512, 0.733);
  EXPECT_NEAR(*cast_ray(grid, from, 0.0, 10.0), 3.0 - from.x(), 1e-12);
  EXPECT_NEAR(*cast_ray(grid, from, kPi, 10.0), from.x() + 1.0, 1e-12);
  EXPECT_NEAR(*cast_ray(grid, from, kPi / 2, 10.0), 2.5 - from.y(), 1e-12);
  EXPECT_NEAR(*cast_ray(grid, from, -kPi / 2, 10.0), from.y() + 0.5, 1e-12);
}

TEST(CastRay, DiagonalRayEntersTheFirstObstacleCell) {
  auto grid = room();
  grid.set_occupied(40, 30, true);  // the cell [1.0, 1.05) x [1.0, 1.05)
  const Vec2 from(0.5, 0.5);
  const double hit = *cast_ray(grid, from, kPi / 4, 10.0);
  EXPECT_NEAR(hit, std::sqrt(2.0) * 0.5, 1e-12);  // enters at its corner (1.0, 1.0)
  // A ray just above the corner misses that cell and goes on to the border.
  EXPECT_GT(*cast_ray(grid, Vec2(0.5, 0.56), kPi / 4, 10.0), 1.0);
}

TEST(CastRay, NothingWithinRangeIsNullopt) {
  const auto grid = room();
  EXPECT_FALSE(cast_ray(grid, Vec2(0.0, 0.0), 0.0, 2.5).has_value());
  EXPECT_TRUE(cast_ray(grid, Vec2(0.0, 0.0), 0.0, 3.5).has_value());
}

TEST(CastRay, FromInsideAnObstacleIsZero) {
  auto grid = room();
  grid.set_occupied(10, 10, true);
  EXPECT_EQ(*cast_ray(grid, grid.cell_center(10, 10), 1.0, 5.0), 0.0);
  EXPECT_EQ(*cast_ray(grid, Vec2(-3.0, 0.0), 1.0, 5.0), 0.0);  // outside the map
}

TEST(CastRayToCircle, EntersTheNearSide) {
  EXPECT_NEAR(*cast_ray_to_circle(Vec2(0, 0), 0.0, Vec2(2, 0), 0.5), 1.5, 1e-12);
  EXPECT_NEAR(*cast_ray_to_circle(Vec2(0, 0), 0.0, Vec2(2, 0.3), 0.5), 2.0 - 0.4, 1e-12);
  EXPECT_FALSE(cast_ray_to_circle(Vec2(0, 0), kPi, Vec2(2, 0), 0.5).has_value());
  EXPECT_FALSE(cast_ray_to_circle(Vec2(0, 0), kPi / 2, Vec2(2, 0), 0.5).has_value());
  EXPECT_EQ(*cast_ray_to_circle(Vec2(2.1, 0), kPi / 2, Vec2(2, 0), 0.5), 0.0);
}

}  // namespace
