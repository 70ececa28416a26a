#include "duo/core/grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace duo::core {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Vec2 origin)
    : width_(width), height_(height), resolution_(resolution), origin_(std::move(origin)) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("grid size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("grid resolution must be positive, got " +
                                std::to_string(resolution));
  }
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

void OccupancyGrid::set_occupied(int ix, int iy, bool occupied) {
  if (!in_bounds(ix, iy)) return;
  cells_[static_cast<std::size_t>(iy) * width_ + ix] = occupied ? 1 : 0;
}

Eigen::Vector2i OccupancyGrid::cell_of(const Vec2& p) const {
  const Vec2 q = (p - origin_) / resolution_;
  return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
}

Vec2 OccupancyGrid::cell_center(int ix, int iy) const {
  return origin_ + resolution_ * Vec2(ix + 0.5, iy + 0.5);
}

bool OccupancyGrid::occupied_at(const Vec2& p) const {
  if (!contains(p)) return true;
  const auto c = cell_of(p);
  return occupied(c.x(), c.y());
}

bool OccupancyGrid::contains(const Vec2& p) const {
  const Vec2 q = p - origin_;
  return q.x() >= 0 && q.y() >= 0 && q.x() <= width_ * resolution_ &&
         q.y() <= height_ * resolution_;
}

void OccupancyGrid::paint_box(const Vec2& center, const Vec2& size) {
  const Vec2 lo = center - 0.5 * size;
  const Vec2 hi = center + 0.5 * size;
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const Vec2 c = cell_center(ix, iy);
      if (c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y()) {
        set_occupied(ix, iy, true);
      }
    }
  }
}

}  // namespace duo::core
