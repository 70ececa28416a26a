#include "duo/controller/cubic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace duo::controller {

CubicSpline::CubicSpline(std::vector<double> t, std::vector<double> y)
    : t_(std::move(t)), y_(std::move(y)) {
  const std::size_t n = t_.size();
  if (n < 2)
    throw std::invalid_argument("a spline needs at least 2 knots, got " + std::to_string(n));
  if (y_.size() != n) throw std::invalid_argument("spline knot times and values differ in count");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t_[i]) || !std::isfinite(y_[i])) {
      throw std::invalid_argument("spline knot " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(t_[i] > t_[i - 1])) {
      throw std::invalid_argument("spline knot " + std::to_string(i) + ": time does not increase");
    }
  }
  // Clamped spline (y'(t0) = y'(tn) = 0): tridiagonal system in the knot second derivatives,
  // solved by the Thomas algorithm (the matrix is diagonally dominant).
  std::vector<double> a(n), b(n), c(n), d(n);
  const double h0 = t_[1] - t_[0], hn = t_[n - 1] - t_[n - 2];
  b[0] = h0 / 3.0;
  c[0] = h0 / 6.0;
  d[0] = (y_[1] - y_[0]) / h0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double hl = t_[i] - t_[i - 1], hr = t_[i + 1] - t_[i];
    a[i] = hl / 6.0;
    b[i] = (hl + hr) / 3.0;
    c[i] = hr / 6.0;
    d[i] = (y_[i + 1] - y_[i]) / hr - (y_[i] - y_[i - 1]) / hl;
  }
  a[n - 1] = hn / 6.0;
  b[n - 1] = hn / 3.0;
  d[n - 1] = -(y_[n - 1] - y_[n - 2]) / hn;
  for (std::size_t i = 1; i < n; ++i) {
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    d[i] -= w * d[i - 1];
  }
  m_.assign(n, 0.0);
  m_[n - 1] = d[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) m_[i] = (d[i] - c[i] * m_[i + 1]) / b[i];
}

CubicSpline::Sample CubicSpline::at(double t) const {
  if (t <= t_.front()) return {y_.front(), 0.0, 0.0};
  if (t >= t_.back()) return {y_.back(), 0.0, 0.0};
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i];
  const double A = (t_[i + 1] - t) / h, B = (t - t_[i]) / h;
  Sample s;
  s.value = A * y_[i] + B * y_[i + 1] +
            ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6.0;
  s.first = (y_[i + 1] - y_[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m_[i] +
            (3.0 * B * B - 1.0) / 6.0 * h * m_[i + 1];
  s.second = A * m_[i] + B * m_[i + 1];
  return s;
}

}  // namespace duo::controller
