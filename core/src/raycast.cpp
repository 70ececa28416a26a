#include "duo/core/raycast.hpp"

#include <cmath>
#include <limits>

namespace duo::core {

std::optional<double> cast_ray(const OccupancyGrid& grid, const Vec2& from, double angle,
                               double max_range) {
  const double res = grid.resolution();
  const Vec2 dir(std::cos(angle), std::sin(angle));
  // In cell units from the grid's origin.
  const Vec2 p = (from - grid.origin()) / res;
  int ix = static_cast<int>(std::floor(p.x()));
  int iy = static_cast<int>(std::floor(p.y()));
  if (grid.occupied(ix, iy)) return 0.0;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_x = dir.x() > 0 ? 1 : -1;
  const int step_y = dir.y() > 0 ? 1 : -1;
  // Ray parameter (in metres) to the next vertical / horizontal cell boundary, and per cell.
  const double delta_x = dir.x() != 0 ? res / std::abs(dir.x()) : kInf;
  const double delta_y = dir.y() != 0 ? res / std::abs(dir.y()) : kInf;
  double next_x = dir.x() != 0 ? ((step_x > 0 ? ix + 1 - p.x() : p.x() - ix) * delta_x) : kInf;
  double next_y = dir.y() != 0 ? ((step_y > 0 ? iy + 1 - p.y() : p.y() - iy) * delta_y) : kInf;

  for (;;) {
    double t;
    if (next_x < next_y) {
      t = next_x;
      ix += step_x;
      next_x += delta_x;
    } else {
      t = next_y;
      iy += step_y;
      next_y += delta_y;
    }
    if (t > max_range) return std::nullopt;
    if (grid.occupied(ix, iy)) return t;
  }
}

std::optional<double> cast_ray_to_circle(const Vec2& from, double angle, const Vec2& centre,
                                         double radius) {
  const Vec2 dir(std::cos(angle), std::sin(angle));
  const Vec2 m = from - centre;
  const double c = m.squaredNorm() - radius * radius;
  if (c <= 0) return 0.0;  // inside
  const double b = m.dot(dir);
  if (b > 0) return std::nullopt;  // pointing away, and outside
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return -b - std::sqrt(disc);
}

}  // namespace duo::core
