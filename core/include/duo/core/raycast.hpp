#pragma once
// Rays on the occupancy grid: what a planar laser scanner sees of the map. Used by the
// simulator's scanner and by the localiser's tests.

#include <optional>

#include "duo/core/geometry.hpp"
#include "duo/core/grid.hpp"

namespace duo::core {

//! Distance [m] from `from` along the direction `angle` (map frame, counter-clockwise from +x)
//! to the boundary of the first obstacle cell the ray enters, or nullopt when there is none
//! within `max_range`. Outside the map counts as an obstacle (the grid's rule), so a ray that
//! leaves the map hits its border. Exact (a grid traversal of Amanatides & Woo, one step per
//! cell crossed), not sampled. A `from` inside an obstacle cell gives 0.
std::optional<double> cast_ray(const OccupancyGrid& grid, const Vec2& from, double angle,
                               double max_range);

//! Distance [m] from `from` along `angle` to where the ray enters the circle (centre, radius),
//! or nullopt when it misses it or the circle is behind. From inside the circle: 0.
std::optional<double> cast_ray_to_circle(const Vec2& from, double angle, const Vec2& centre,
                                         double radius);

}  // namespace duo::core
