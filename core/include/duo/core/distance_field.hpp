#pragma once
// A smooth Euclidean signed distance field to the nearest obstacle, built once per scenario.

#include <vector>

#include "duo/core/grid.hpp"

namespace duo::core {

//! Signed distance [m] from a point to the nearest obstacle cell (the cell's closed square) or
//! to the map's outside: positive in free space, negative inside obstacles (minus the distance
//! to the nearest free square).
//!
//! Built with the exact EDT of Felzenszwalb & Huttenlocher on a lattice of half-cell spacing
//! (cell centres, edge midpoints and corners). The nearest point of a union of cell squares to
//! such a node is itself a node, so the field is exact at every node; between nodes it is
//! bicubic (Catmull-Rom) interpolation, so the value is C1 and its gradient is continuous: fit
//! for a gradient-based optimiser. Immutable after build, so queries are thread-safe.
class DistanceField {
 public:
  //! Cells of obstacle padding around the map (the map's outside), so that values just outside
  //! the map are exact down to -kPadCells * resolution.
  static constexpr int kPadCells = 4;

  DistanceField() = default;
  //! Throws std::invalid_argument on an empty grid.
  explicit DistanceField(const OccupancyGrid& grid);

  //! Interpolated signed distance at p [m]. Points outside the map get a negative value; beyond
  //! the padding it keeps decreasing with the distance to the padded box.
  double distance(const Vec2& p) const;
  //! Value and gradient (d distance / d p) together; `gradient` may be null.
  double distance(const Vec2& p, Vec2* gradient) const;

  //! The exact value at lattice node (a, b): x = lattice_origin.x + a * spacing, likewise y.
  double node(int a, int b) const { return nodes_[static_cast<std::size_t>(b) * nx_ + a]; }
  int nodes_x() const { return nx_; }
  int nodes_y() const { return ny_; }
  double spacing() const { return h_; }
  const Vec2& lattice_origin() const { return lattice_origin_; }

  const OccupancyGrid& grid() const { return grid_; }
  bool empty() const { return nodes_.empty(); }

 private:
  double sample(int ix, int iy) const;  // node value, clamped at the padded border
  double interpolate(double u, double v, Vec2* gradient) const;  // u, v in lattice units
  OccupancyGrid grid_;
  int nx_{0}, ny_{0};  // lattice node counts (grid plus the padding ring, half-cell spacing)
  double h_{0.0};      // lattice spacing [m]: half a cell
  Vec2 lattice_origin_{Vec2::Zero()};
  std::vector<double> nodes_;
};

//! Squared-distance transform of Felzenszwalb & Huttenlocher (2012) in place on a row-major
//! nx-by-ny lattice of unit spacing: f holds 0 on the feature nodes and a large value elsewhere;
//! afterwards f holds the squared distance to the nearest feature node. Exposed for the tests.
void squared_distance_transform(std::vector<double>& f, int nx, int ny);

}  // namespace duo::core
