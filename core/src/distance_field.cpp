#include "duo/core/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace duo::core {
namespace {

// Stands in for "no feature here"; large enough, small enough that adding squares cannot
// overflow into infinity (keeps the parabola intersections finite).
constexpr double kFar = 1e20;

// The 1-D lower envelope of parabolas: d[q] = min_p (q - p)^2 + f[p], over n samples with
// stride `stride`. v, z, d are scratch of size n, n + 1, n.
void transform_1d(double* data, int n, int stride, std::vector<int>& v, std::vector<double>& z,
                  std::vector<double>& d) {
  auto f = [&](int q) { return data[static_cast<std::ptrdiff_t>(q) * stride]; };
  auto intersection = [&](int q, int p) {
    return ((f(q) + double(q) * q) - (f(p) + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (k > 0 && s <= z[k]) {  // the new parabola hides the last one of the envelope
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f(v[k]);
  }
  for (int q = 0; q < n; ++q) data[static_cast<std::ptrdiff_t>(q) * stride] = d[q];
}

// Catmull-Rom weights and their derivatives for the four nodes around t in [0, 1).
struct CubicWeights {
  double w[4];
  double dw[4];
};

CubicWeights catmull_rom(double t) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return {{0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2), 0.5 * (-3 * t3 + 4 * t2 + t),
           0.5 * (t3 - t2)},
          {0.5 * (-3 * t2 + 4 * t - 1), 0.5 * (9 * t2 - 10 * t), 0.5 * (-9 * t2 + 8 * t + 1),
           0.5 * (3 * t2 - 2 * t)}};
}

}  // namespace

void squared_distance_transform(std::vector<double>& f, int nx, int ny) {
  if (nx <= 0 || ny <= 0 || f.size() != static_cast<std::size_t>(nx) * ny) {
    throw std::invalid_argument("squared_distance_transform: lattice size does not match data");
  }
  const int n = std::max(nx, ny);
  std::vector<int> v(n);
  std::vector<double> z(n + 1), d(n);
  for (int x = 0; x < nx; ++x) transform_1d(f.data() + x, ny, nx, v, z, d);  // columns
  for (int y = 0; y < ny; ++y) {
    transform_1d(f.data() + static_cast<std::ptrdiff_t>(y) * nx, nx, 1, v, z, d);  // rows
  }
}

DistanceField::DistanceField(const OccupancyGrid& grid) : grid_(grid) {
  if (grid.width() <= 0 || grid.height() <= 0) {
    throw std::invalid_argument("distance field: the grid is empty");
  }
  const int pw = grid.width() + 2 * kPadCells;  // padded cell counts
  const int ph = grid.height() + 2 * kPadCells;
  nx_ = 2 * pw + 1;
  ny_ = 2 * ph + 1;
  h_ = 0.5 * grid.resolution();
  lattice_origin_ = grid.origin() - Vec2::Constant(kPadCells * grid.resolution());

  // A padded cell is an obstacle when the grid says so; the padding is the map's outside.
  auto padded_occupied = [&](int px, int py) {
    return grid.occupied(px - kPadCells, py - kPadCells);
  };
  // Node (a, b) touches the cells whose closed squares contain it: one, two or four of them.
  const std::size_t count = static_cast<std::size_t>(nx_) * ny_;
  std::vector<double> to_obstacle(count, kFar), to_free(count, kFar);
  for (int b = 0; b < ny_; ++b) {
    const int y0 = (b % 2 == 1) ? (b - 1) / 2 : b / 2 - 1;
    const int y1 = (b % 2 == 1) ? y0 : b / 2;
    for (int a = 0; a < nx_; ++a) {
      const int x0 = (a % 2 == 1) ? (a - 1) / 2 : a / 2 - 1;
      const int x1 = (a % 2 == 1) ? x0 : a / 2;
      bool touches_obstacle = false, touches_free = false;
      for (int py = y0; py <= y1; ++py) {
        for (int px = x0; px <= x1; ++px) {
          (padded_occupied(px, py) ? touches_obstacle : touches_free) = true;
        }
      }
      const std::size_t i = static_cast<std::size_t>(b) * nx_ + a;
      if (touches_obstacle) to_obstacle[i] = 0;
      if (touches_free) to_free[i] = 0;
    }
  }
  squared_distance_transform(to_obstacle, nx_, ny_);
  const bool any_free =
      std::any_of(to_free.begin(), to_free.end(), [](double v) { return v == 0; });
  if (any_free) squared_distance_transform(to_free, nx_, ny_);

  nodes_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    // A map with no free cell at all: every node is "deep inside", bounded by the lattice size.
    const double free_sq = any_free ? to_free[i] : double(nx_) * nx_ + double(ny_) * ny_;
    nodes_[i] = to_obstacle[i] > 0 ? h_ * std::sqrt(to_obstacle[i]) : -h_ * std::sqrt(free_sq);
  }
}

double DistanceField::sample(int ix, int iy) const {
  ix = std::clamp(ix, 0, nx_ - 1);
  iy = std::clamp(iy, 0, ny_ - 1);
  return nodes_[static_cast<std::size_t>(iy) * nx_ + ix];
}

double DistanceField::interpolate(double u, double v, Vec2* gradient) const {
  // Keep t in [0, 1) with the top node exactly reachable: at u = nx-1 use cell nx-2, t = 1.
  const int i = std::min(static_cast<int>(std::floor(u)), nx_ - 2);
  const int j = std::min(static_cast<int>(std::floor(v)), ny_ - 2);
  const CubicWeights wx = catmull_rom(u - i);
  const CubicWeights wy = catmull_rom(v - j);
  // The 4 x 4 nodes around the point; away from the lattice border, read them in place.
  double patch[4][4];
  if (i >= 1 && j >= 1 && i + 2 < nx_ && j + 2 < ny_) {
    const double* base = nodes_.data() + static_cast<std::size_t>(j - 1) * nx_ + (i - 1);
    for (int m = 0; m < 4; ++m) {
      for (int k = 0; k < 4; ++k) patch[m][k] = base[static_cast<std::size_t>(m) * nx_ + k];
    }
  } else {
    for (int m = 0; m < 4; ++m) {
      for (int k = 0; k < 4; ++k) patch[m][k] = sample(i - 1 + k, j - 1 + m);
    }
  }
  double value = 0, du = 0, dv = 0;
  for (int m = 0; m < 4; ++m) {
    double row = 0, row_du = 0;
    for (int k = 0; k < 4; ++k) {
      row += wx.w[k] * patch[m][k];
      row_du += wx.dw[k] * patch[m][k];
    }
    value += wy.w[m] * row;
    du += wy.w[m] * row_du;
    dv += wy.dw[m] * row;
  }
  if (gradient != nullptr) *gradient = Vec2(du, dv) / h_;
  return value;
}

double DistanceField::distance(const Vec2& p) const { return distance(p, nullptr); }

double DistanceField::distance(const Vec2& p, Vec2* gradient) const {
  if (nodes_.empty()) throw std::logic_error("distance field: queried before it was built");
  const Vec2 q = (p - lattice_origin_) / h_;
  const Vec2 hi(nx_ - 1, ny_ - 1);
  const Vec2 clamped = q.cwiseMax(Vec2::Zero()).cwiseMin(hi);
  if (clamped == q) return interpolate(q.x(), q.y(), gradient);
  // Beyond the padding: the border value, less the way out to p (pointing back inside).
  Vec2 inner_gradient;
  const double border = interpolate(clamped.x(), clamped.y(), &inner_gradient);
  const Vec2 out = (q - clamped) * h_;
  const double away = out.norm();
  if (gradient != nullptr) {
    // Along the outward direction the value falls at slope 1; across it, the border's slope.
    Vec2 g = inner_gradient;
    for (int axis = 0; axis < 2; ++axis) {
      if (out[axis] != 0) g[axis] = -out[axis] / away;
    }
    *gradient = g;
  }
  return border - away;
}

}  // namespace duo::core
