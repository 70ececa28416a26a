#pragma once
// A smooth Euclidean signed distance field to the nearest obstacle, built once per scenario.

#include <vector>

#include "duo/core/grid.hpp"

namespace duo::core {

//! Signed distance [m] from a point to the nearest obstacle cell (the cell's square) or to the
//! map's outside: positive in free space, negative inside obstacles. Exact EDT (Felzenszwalb &
//! Huttenlocher) on the cell centres, then bicubic interpolation, so the value is C1 and its
//! gradient is continuous: fit for a gradient-based optimiser. Immutable after build, so
//! queries are thread-safe.
class DistanceField {
 public:
  DistanceField() = default;
  explicit DistanceField(const OccupancyGrid& grid);

  //! Interpolated signed distance at p [m]. Points outside the map get a negative value.
  double distance(const Vec2& p) const;
  //! Value and gradient (d distance / d p) together.
  double distance(const Vec2& p, Vec2* gradient) const;

  const OccupancyGrid& grid() const { return grid_; }

 private:
  double sample(int ix, int iy) const;  // node value, clamped at the padded border
  OccupancyGrid grid_;
  int nx_{0}, ny_{0};     // node counts (grid plus a padding ring)
  std::vector<double> nodes_;
};

}  // namespace duo::core
