#include "kkt_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace duo::planner::internal {
namespace {

// A pivot this small is no pivot: its inverse would overflow. Nothing relative: an
// interior-point KKT matrix has pivots from 1e-12 to 1e12 that are all meant (barrier
// terms of active and inactive rows); Ipopt checks each solve's residual itself.
constexpr double kPivotMin = 1e-280;

}  // namespace

void KktLdlt::analyze(int n, const int* row_begin, const int* columns) {
  if (n < 0) throw std::invalid_argument("kkt ldlt: negative size");
  n_ = n;
  const int nnz = row_begin[n];
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(static_cast<std::size_t>(nnz + n));
  for (int r = 0; r < n; ++r) {
    for (int k = row_begin[r]; k < row_begin[r + 1]; ++k) {
      const int c = columns[k];
      if (c < 0 || c >= n) throw std::invalid_argument("kkt ldlt: column index out of range");
      entries.emplace_back(std::max(r, c), std::min(r, c), 0.0);
    }
  }
  // Every diagonal entry, so a structurally empty one (a constraint row without its
  // regularisation) still gets a place for the fill that eliminating its slack puts there.
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, 0.0);
  lower_.resize(n, n);
  lower_.setFromTriplets(entries.begin(), entries.end());
  lower_.makeCompressed();
  // Where each input entry lands: duplicates of one position add up, as Ipopt's own
  // converters do.
  target_.assign(static_cast<std::size_t>(nnz), 0);
  for (int r = 0; r < n; ++r) {
    for (int k = row_begin[r]; k < row_begin[r + 1]; ++k) {
      const int row = std::max(r, columns[k]), col = std::min(r, columns[k]);
      const int* first = lower_.innerIndexPtr() + lower_.outerIndexPtr()[col];
      const int* last = lower_.innerIndexPtr() + lower_.outerIndexPtr()[col + 1];
      target_[static_cast<std::size_t>(k)] =
          static_cast<int>(std::lower_bound(first, last, row) - lower_.innerIndexPtr());
    }
  }
  ldlt_.analyzePattern(lower_);
}

KktLdlt::Factorization KktLdlt::factor(const double* values) {
  double* slots = lower_.valuePtr();
  std::fill(slots, slots + lower_.nonZeros(), 0.0);
  for (std::size_t k = 0; k < target_.size(); ++k) slots[target_[k]] += values[k];
  ldlt_.factorize(lower_);
  Factorization f;
  if (ldlt_.info() != Eigen::Success) return f;
  const auto& d = ldlt_.vectorD();
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(d[i]) || std::abs(d[i]) < kPivotMin) return f;
    if (d[i] > 0)
      ++f.positive;
    else
      ++f.negative;
  }
  f.ok = true;
  return f;
}

void KktLdlt::solve(double* rhs, int count) const {
  for (int k = 0; k < count; ++k) {
    Eigen::Map<Eigen::VectorXd> b(rhs + static_cast<std::ptrdiff_t>(k) * n_, n_);
    b = ldlt_.solve(b).eval();
  }
}

}  // namespace duo::planner::internal
