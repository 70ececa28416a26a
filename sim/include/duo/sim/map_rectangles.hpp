#pragma once
// The map's obstacle cells merged into few rectangles, so the physics world holds a handful of
// static boxes instead of one per cell.

#include <vector>

#include "duo/core/grid.hpp"

namespace duo::sim {

//! A block of cells [x0, x0 + width) x [y0, y0 + height) in grid indices.
struct CellRect {
  int x0{0};
  int y0{0};
  int width{0};
  int height{0};
  bool operator==(const CellRect&) const = default;
};

//! Covers exactly the occupied cells of `grid` with disjoint rectangles: runs of each row,
//! grown upwards while the row above holds the same run (greedy, deterministic).
std::vector<CellRect> merge_occupied_cells(const core::OccupancyGrid& grid);

}  // namespace duo::sim
