#include "duo/core/obstacle_distance.hpp"

#include <algorithm>
#include <cmath>

namespace duo::core {

double distance_to_cell(const OccupancyGrid& grid, const Vec2& p, int ix, int iy) {
  const Vec2 lo = grid.origin() + grid.resolution() * Vec2(ix, iy);
  const Vec2 hi = lo + Vec2::Constant(grid.resolution());
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

ObstacleHit nearest_obstacle(const OccupancyGrid& grid, const Vec2& p, double search_radius) {
  ObstacleHit hit;
  const Vec2 lo = grid.origin();
  const Vec2 hi = grid.origin() + grid.size_m();
  if (!p.allFinite() || !(p.x() > lo.x() && p.y() > lo.y() && p.x() < hi.x() && p.y() < hi.y())) {
    hit.distance = 0;
    hit.map_edge = true;
    return hit;
  }
  hit.distance = std::min({p.x() - lo.x(), p.y() - lo.y(), hi.x() - p.x(), hi.y() - p.y()});
  hit.map_edge = true;
  const double r = std::max(0.0, std::min(search_radius, hit.distance));  // no need to look past
  const double res = grid.resolution();
  const auto clamp_x = [&](double v) {
    return static_cast<int>(std::clamp(std::floor((v - lo.x()) / res), 0.0, grid.width() - 1.0));
  };
  const auto clamp_y = [&](double v) {
    return static_cast<int>(std::clamp(std::floor((v - lo.y()) / res), 0.0, grid.height() - 1.0));
  };
  // One cell of slack each side, so that a square exactly r away is not missed by rounding.
  const int x0 = clamp_x(p.x() - r - res), x1 = clamp_x(p.x() + r + res);
  const int y0 = clamp_y(p.y() - r - res), y1 = clamp_y(p.y() + r + res);
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      if (!grid.occupied(ix, iy)) continue;
      const double d = distance_to_cell(grid, p, ix, iy);
      if (d < hit.distance) {
        hit.distance = d;
        hit.map_edge = false;
        hit.cell = {ix, iy};
      }
    }
  }
  return hit;
}

}  // namespace duo::core
