#include "duo/sim/polygon.hpp"

namespace duo::sim {

bool point_in_polygon(const std::vector<core::Vec2>& ring, const core::Vec2& p) {
  bool inside = false;
  const std::size_t n = ring.size();
  if (n < 3) return false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const core::Vec2& a = ring[i];
    const core::Vec2& b = ring[j];
    // Does the edge a-b cross the horizontal ray from p towards +x?
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace duo::sim
