#pragma once
// Exact distances from a point to the obstacles of a grid, by scanning the cells near it: the
// ground truth the scenario rules and the feasibility checker measure with (the smooth
// DistanceField is the planner's fast approximation of the same quantity).

#include <limits>

#include "duo/core/grid.hpp"

namespace duo::core {

//! The nearest obstacle to a point: an obstacle cell's closed square, or the map's edge.
struct ObstacleHit {
  double distance{std::numeric_limits<double>::infinity()};  // [m]; 0 on or inside
  bool map_edge{false};          // the nearest obstacle is the outside of the map
  Eigen::Vector2i cell{-1, -1};  // else the nearest obstacle cell
};

//! Distance from p to the nearest obstacle cell square or to the outside of the map. Exact when
//! the result is at most `search_radius` [m]; a larger result only says "farther than that".
//! Points on the map's edge, outside it or in an obstacle cell get 0.
ObstacleHit nearest_obstacle(const OccupancyGrid& grid, const Vec2& p, double search_radius);

//! Distance from p to the closed square of cell (ix, iy).
double distance_to_cell(const OccupancyGrid& grid, const Vec2& p, int ix, int iy);

}  // namespace duo::core
