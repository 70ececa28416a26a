#pragma once
// The planner's stage-2 tests plan in one 6 m x 4 m room of 5 cm cells, with box obstacles
// given by their lower and upper corners.
#include <utility>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/grid.hpp"

namespace duo::planner::test_rooms {

inline core::DistanceField room(const std::vector<std::pair<core::Vec2, core::Vec2>>& boxes = {}) {
  core::OccupancyGrid grid(120, 80, 0.05);
  for (const auto& [lo, hi] : boxes) grid.paint_box(0.5 * (lo + hi), hi - lo);
  return core::DistanceField(grid);
}

}  // namespace duo::planner::test_rooms
