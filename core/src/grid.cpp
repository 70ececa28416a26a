#include "duo/core/grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duo/common/input.hpp"

namespace duo::core {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Vec2 origin)
    : width_(width), height_(height), resolution_(resolution), origin_(std::move(origin)) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("grid size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("grid resolution must be positive, got " +
                                input::number(resolution));
  }
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

void OccupancyGrid::set_occupied(int ix, int iy, bool occupied) {
  if (!in_bounds(ix, iy)) return;
  cells_[static_cast<std::size_t>(iy) * width_ + ix] = occupied ? 1 : 0;
}

Eigen::Vector2i OccupancyGrid::cell_of(const Vec2& p) const {
  // Far outside the map every cell is the same (outside = obstacle), so clamp before the cast:
  // a huge or non-finite coordinate must not overflow int (found by fuzz_plan).
  constexpr double kFar = 1 << 24;
  const auto index = [](double v) {
    v = std::floor(v);
    if (!(v > -kFar)) v = -kFar;  // also NaN
    if (v > kFar) v = kFar;
    return static_cast<int>(v);
  };
  const Vec2 q = (p - origin_) / resolution_;
  return {index(q.x()), index(q.y())};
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
  if (!lo.allFinite() || !hi.allFinite()) return;
  // Visit only the cells near the box (one cell of slack each side), then decide each one by
  // the exact test on its centre, so rounding in the index range cannot change the result.
  auto first = [&](double v, double o, int n) {
    return static_cast<int>(std::clamp(std::floor((v - o) / resolution_) - 1.0, 0.0, double(n)));
  };
  auto last = [&](double v, double o, int n) {
    return static_cast<int>(std::clamp(std::ceil((v - o) / resolution_) + 1.0, -1.0, n - 1.0));
  };
  const int x0 = first(lo.x(), origin_.x(), width_), x1 = last(hi.x(), origin_.x(), width_);
  const int y0 = first(lo.y(), origin_.y(), height_), y1 = last(hi.y(), origin_.y(), height_);
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const Vec2 c = cell_center(ix, iy);
      if (c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y()) {
        set_occupied(ix, iy, true);
      }
    }
  }
}

}  // namespace duo::core
