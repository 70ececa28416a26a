// The exact obstacle distance the rules and the checker measure with, and its agreement with
// the smooth distance field the planner uses.
#include <gtest/gtest.h>

#include <random>

#include "duo/core/distance_field.hpp"
#include "duo/core/obstacle_distance.hpp"
#include "duo/core/scenario.hpp"

namespace duo::core {
namespace {

OccupancyGrid room() {
  OccupancyGrid g(40, 30, 0.1);                 // 4 x 3 m
  g.paint_box(Vec2(2.0, 1.5), Vec2(0.4, 0.2));  // cells [1.8, 2.2] x [1.4, 1.6]
  return g;
}

TEST(NearestObstacle, MeasuresToTheCellSquare) {
  const OccupancyGrid g = room();
  const ObstacleHit side = nearest_obstacle(g, Vec2(2.0, 1.9), 1.0);
  EXPECT_NEAR(side.distance, 0.3, 1e-12);
  EXPECT_FALSE(side.map_edge);
  EXPECT_EQ(g.cell_center(side.cell.x(), side.cell.y()).y(), 1.55);
  const ObstacleHit corner = nearest_obstacle(g, Vec2(2.5, 1.9), 1.0);
  EXPECT_NEAR(corner.distance, std::hypot(0.3, 0.3), 1e-12);
}

TEST(NearestObstacle, TheEdgeOfTheMapIsAnObstacle) {
  const OccupancyGrid g = room();
  const ObstacleHit hit = nearest_obstacle(g, Vec2(0.15, 2.0), 1.0);
  EXPECT_NEAR(hit.distance, 0.15, 1e-12);
  EXPECT_TRUE(hit.map_edge);
  EXPECT_EQ(nearest_obstacle(g, Vec2(-1.0, 2.0), 1.0).distance, 0.0);
  EXPECT_EQ(nearest_obstacle(g, Vec2(4.0, 2.0), 1.0).distance, 0.0) << "on the edge";
  EXPECT_EQ(nearest_obstacle(g, Vec2(2.0, 1.5), 1.0).distance, 0.0) << "inside a cell";
}

TEST(NearestObstacle, BeyondTheSearchRadiusOnlySaysFarther) {
  const OccupancyGrid g = room();
  const ObstacleHit hit = nearest_obstacle(g, Vec2(2.0, 2.2), 0.3);  // the box is 0.6 m away
  EXPECT_GT(hit.distance, 0.3);
}

TEST(NearestObstacle, AgreesWithTheDistanceFieldOnLab8) {
  const Scenario s = load_scenario(std::string(DUO_SOURCE_DIR) + "/scenarios/lab-8.yaml");
  const DistanceField df(s.grid);
  std::mt19937 rng{17};
  std::uniform_real_distribution<double> ux(0.01, 4.99), uy(0.01, 3.49);
  for (int n = 0; n < 2000; ++n) {
    const Vec2 p(ux(rng), uy(rng));
    const double exact = nearest_obstacle(s.grid, p, 10.0).distance;
    if (exact == 0) continue;  // inside an obstacle: the field is negative there
    EXPECT_NEAR(df.distance(p), exact, 0.4 * df.spacing()) << p.transpose();
  }
}

}  // namespace
}  // namespace duo::core
