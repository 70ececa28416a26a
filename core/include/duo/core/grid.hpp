#pragma once
// The occupancy grid every planner query runs on.

#include <cstdint>
#include <vector>

#include "duo/core/geometry.hpp"

namespace duo::core {

//! A 2-D occupancy grid. Cell (ix, iy) covers
//! [origin.x + ix*res, origin.x + (ix+1)*res) x [origin.y + iy*res, ...); row iy = 0 is the
//! bottom of the map (y = origin.y), as map_server's lower-left origin. Everything outside the
//! grid counts as an obstacle.
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  //! All cells free. Throws std::invalid_argument on a non-positive size or resolution.
  OccupancyGrid(int width, int height, double resolution, Vec2 origin = Vec2::Zero());

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }
  Vec2 size_m() const { return {width_ * resolution_, height_ * resolution_}; }

  bool in_bounds(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  //! True for an obstacle cell, and for any cell outside the grid.
  bool occupied(int ix, int iy) const {
    return !in_bounds(ix, iy) || cells_[static_cast<std::size_t>(iy) * width_ + ix] != 0;
  }
  void set_occupied(int ix, int iy, bool occupied);
  //! The cell containing a point (floor); may be out of bounds.
  Eigen::Vector2i cell_of(const Vec2& p) const;
  Vec2 cell_center(int ix, int iy) const;
  //! Occupancy at a point; outside the map is occupied.
  bool occupied_at(const Vec2& p) const;
  bool contains(const Vec2& p) const;
  //! Marks every cell whose centre lies in the axis-aligned box as occupied.
  void paint_box(const Vec2& center, const Vec2& size);

  //! Row-major, row 0 at the bottom: 0 free, 1 obstacle.
  const std::vector<std::uint8_t>& cells() const { return cells_; }

 private:
  int width_{0};
  int height_{0};
  double resolution_{0.05};
  Vec2 origin_{Vec2::Zero()};
  std::vector<std::uint8_t> cells_;
};

}  // namespace duo::core
