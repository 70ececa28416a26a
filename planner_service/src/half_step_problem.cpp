#include "half_step_problem.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "duo/planner/constraints.hpp"
#include "duo/planner/costs/obstacle.hpp"

namespace duo::planner::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kHessianBand = 2;  // terms couple points at most two apart (smoothness)

}  // namespace

HalfStepProblem::HalfStepProblem(RobotPath path, RobotPath other, bool path_is_left,
                                 const HalfStepSettings& s, const std::vector<int>& assignment)
    : path_(std::move(path)),
      other_(std::move(other)),
      path_is_left_(path_is_left),
      s_(s),
      expansion_(s.expansion),
      n_(static_cast<int>(path_.size())) {
  const double L2 = s.step_length_max * s.step_length_max;
  for (int i = 0; i + 1 < n_; ++i) rows_.push_back({Kind::kStep, i, 0.0, L2});
  for (int i = 0; i + 1 < n_; ++i)
    rows_.push_back({Kind::kTurn, i, -s.step_turn_max, s.step_turn_max});
  for (int i = 0; i + 1 < n_; ++i) rows_.push_back({Kind::kHeading, i, -kInf, 0.0});
  // Clearance and separation rows are added by add_active_rows, like the pairs below.
  sep_lo_ = expansion_.lower_bound() + s.separation_margin;
  sep_hi_ = expansion_.upper_bound() - s.separation_margin;
  clearance_active_.assign(n_, false);
  separation_active_.assign(n_, false);
  // Coverage: each circle's centre on its assigned chord, between the two robots.
  for (std::size_t j = 0; j < assignment.size(); ++j) {
    const int q = assignment[j];
    if (q < 0) continue;
    if (!s.coverage_hard) soft_coverage_.push_back({q, s.circles[j].center});
    for (int part = s.coverage_hard ? 0 : 1; part < 3; ++part) {
      Row r = part == 0
                  ? Row{Kind::kCoverage, q, -s.coverage_line_tolerance, s.coverage_line_tolerance}
                  : Row{Kind::kCoverage, q, s.coverage_span_min, kInf};
      r.edge = part;
      r.point = s.circles[j].center;
      rows_.push_back(r);
    }
  }
  // Pairs and samples that can matter, by their distance now.
  object_active_.assign(n_, std::vector<bool>(s.objects.size(), false));
  chord_active_.resize(n_);
  chord_samples_.assign(n_, 0);
  for (int i = 1; i + 1 < n_; ++i) {
    const double d = (path_[i].head<2>() - other_[i].head<2>()).norm();
    const double span = std::max(1.5 * d, std::min(expansion_.upper_bound(), 4.0));
    chord_samples_[i] = static_cast<int>(std::ceil(span / s.chord_sample_spacing));
    chord_active_[i].assign(chord_samples_[i], false);
  }
  int added = 0;
  add_active_rows(false, &added);
  build_structure();
}

void HalfStepProblem::add_active_rows(bool only_violated, int* added) {
  const double far = only_violated ? 0.0 : s_.active_distance;
  for (int i = 1; i + 1 < n_; ++i) {
    const core::Vec2 p = path_[i].head<2>();
    if (!clearance_active_[i] && s_.field->distance(p) < s_.clearance_min + far) {
      clearance_active_[i] = true;
      rows_.push_back({Kind::kClearance, i, s_.clearance_min, kInf});
      ++*added;
    }
    const double d = (p - other_[i].head<2>()).norm();
    if (!separation_active_[i] && (d < sep_lo_ + far || d > sep_hi_ - far)) {
      separation_active_[i] = true;
      rows_.push_back({Kind::kSeparation, i, sep_lo_, sep_hi_});
      ++*added;
    }
    for (std::size_t k = 0; k < s_.objects.size() && s_.hard_object_clearance; ++k) {
      if (object_active_[i][k]) continue;
      const double slack = k < s_.object_slack.size() ? s_.object_slack[k] : 0.0;
      const double need = s_.object_clearance + s_.objects[k].size / std::sqrt(2.0) - slack;
      if ((p - s_.objects[k].position).norm() < need + far) {
        object_active_[i][k] = true;
        Row r{Kind::kObject, i, need * need, kInf};
        r.point = s_.objects[k].position;
        rows_.push_back(r);
        ++*added;
      }
    }
    const int K = chord_samples_[i];
    for (int k = 0; k < K; ++k) {
      if (chord_active_[i][k]) continue;
      const double tau = double(k + 1) / double(K + 1);
      const core::Vec2 q = (1.0 - tau) * p + tau * other_[i].head<2>();
      if (s_.field->distance(q) < s_.chord_clearance_min + far) {
        chord_active_[i][k] = true;
        Row r{Kind::kChord, i, s_.chord_clearance_min, kInf};
        r.tau = tau;
        rows_.push_back(r);
        ++*added;
      }
    }
  }
}

int HalfStepProblem::activate_violated() {
  int added = 0;
  add_active_rows(true, &added);
  if (added > 0) build_structure();
  return added;
}

int HalfStepProblem::var_of(int point, int component) const {
  if (point <= 0 || point >= n_ - 1) return -1;
  return 3 * (point - 1) + component;
}

void HalfStepProblem::build_structure() {
  jac_rows_.clear();
  jac_cols_.clear();
  jac_row_begin_.clear();
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    jac_row_begin_.push_back(static_cast<int>(jac_rows_.size()));
    const LocalTerm t = evaluate(rows_[r]);
    for (int k = 0; k < t.points; ++k) {
      for (int c = 0; c < 3; ++c) {
        const int v = var_of(t.index[k], c);
        if (v < 0) continue;
        jac_rows_.push_back(static_cast<int>(r));
        jac_cols_.push_back(v);
      }
    }
  }
  jac_row_begin_.push_back(static_cast<int>(jac_rows_.size()));
  // Hessian: a fixed band, lower triangle, row by row.
  const int nv = num_variables();
  hess_row_begin_.assign(nv + 1, 0);
  int pos = 0;
  for (int r = 0; r < nv; ++r) {
    hess_row_begin_[r] = pos;
    const int first = 3 * std::max(0, r / 3 - kHessianBand);
    pos += r - first + 1;
  }
  hess_row_begin_[nv] = pos;
  hess_nnz_ = pos;
}

int HalfStepProblem::hess_pos(int r, int c) const {
  const int first = 3 * std::max(0, r / 3 - kHessianBand);
  return hess_row_begin_[r] + (c - first);
}

void HalfStepProblem::set_variables(const double* x) {
  for (int i = 1; i + 1 < n_; ++i) {
    for (int c = 0; c < 3; ++c) path_[i][c] = x[3 * (i - 1) + c];
  }
}

void HalfStepProblem::get_variables(double* x) const {
  for (int i = 1; i + 1 < n_; ++i) {
    for (int c = 0; c < 3; ++c) x[3 * (i - 1) + c] = path_[i][c];
  }
}

template <typename F>
void HalfStepProblem::for_each_cost_term(F&& f) const {
  const core::Weights& w = s_.weights;
  for (int i = 1; i + 1 < n_; ++i) f(smoothness_term(path_, i, s_.smoothness), w.a1);
  for (int i = 0; i + 1 < n_; ++i) f(distance_term(path_, i, s_.distance), w.a2);
  for (int i = 1; i + 1 < n_; ++i) {
    for (const core::Circle& c : s_.circles) {
      if ((path_[i].head<2>() - c.center).norm() < c.radius)
        f(object_term(path_, i, c, w.K2), w.a3);
    }
  }
  if (s_.expansion.mode != core::ExpansionCost::kNone) {
    for (int i = 1; i + 1 < n_; ++i) f(expansion_.term(path_, other_, i), w.a4);
  }
  // Elastic coverage (early half-steps): weight * cross^2, cross linear in this robot's point.
  for (const auto& [i, c] : soft_coverage_) {
    LocalTerm t = coverage_term(path_, other_, path_is_left_, i, 0, c);
    const Eigen::Vector2d g = t.gradient.head<2>();
    const double v = t.value;
    t.value = s_.coverage_weight * v * v;
    t.gradient.head<2>() = 2.0 * s_.coverage_weight * v * g;
    t.hessian.block<2, 2>(0, 0) = 2.0 * s_.coverage_weight * g * g.transpose();
    f(t, 1.0);
  }
}

double HalfStepProblem::objective() const {
  double sum = 0.0;
  for_each_cost_term([&](const LocalTerm& t, double weight) { sum += weight * t.value; });
  return sum;
}

void HalfStepProblem::objective_gradient(double* grad) const {
  std::fill(grad, grad + num_variables(), 0.0);
  for_each_cost_term([&](const LocalTerm& t, double weight) {
    for (int k = 0; k < t.points; ++k) {
      for (int c = 0; c < 3; ++c) {
        const int v = var_of(t.index[k], c);
        if (v >= 0) grad[v] += weight * t.gradient[3 * k + c];
      }
    }
  });
}

LocalTerm HalfStepProblem::evaluate(const Row& r) const {
  switch (r.kind) {
    case Kind::kStep:
      return step_length_sq_term(path_, r.i);
    case Kind::kTurn:
      return turn_term(path_, r.i);
    case Kind::kHeading:
      return heading_term(path_, r.i, s_.sin_heading_tolerance);
    case Kind::kClearance:
      return clearance_term(path_, r.i, *s_.field);
    case Kind::kSeparation:
      return separation_term(path_, other_, r.i);
    case Kind::kObject:
      return object_clearance_sq_term(path_, r.i, r.point);
    case Kind::kCoverage:
      return coverage_term(path_, other_, path_is_left_, r.i, r.edge, r.point);
    case Kind::kChord:
      return chord_clearance_term(path_, other_, r.i, r.tau, *s_.field);
  }
  return {};
}

double HalfStepProblem::value(const Row& r) const {
  switch (r.kind) {
    case Kind::kClearance:
      return s_.field->distance(path_[r.i].head<2>());
    case Kind::kChord:
      return s_.field->distance((1.0 - r.tau) * path_[r.i].head<2>() +
                                r.tau * other_[r.i].head<2>());
    default:
      return evaluate(r).value;
  }
}

void HalfStepProblem::constraint_values(double* g) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) g[r] = value(rows_[r]);
}

void HalfStepProblem::constraint_bounds(double* lo, double* hi) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    lo[r] = rows_[r].lo;
    hi[r] = rows_[r].hi;
  }
}

void HalfStepProblem::jacobian_structure(int* rows, int* cols) const {
  std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
  std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
}

void HalfStepProblem::jacobian_values(double* values) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const LocalTerm t = evaluate(rows_[r]);
    int pos = jac_row_begin_[r];
    for (int k = 0; k < t.points; ++k) {
      for (int c = 0; c < 3; ++c) {
        if (var_of(t.index[k], c) < 0) continue;
        values[pos++] = t.gradient[3 * k + c];
      }
    }
  }
}

void HalfStepProblem::hessian_structure(int* rows, int* cols) const {
  const int nv = num_variables();
  for (int r = 0; r < nv; ++r) {
    const int first = 3 * std::max(0, r / 3 - kHessianBand);
    for (int c = first; c <= r; ++c) {
      rows[hess_pos(r, c)] = r;
      cols[hess_pos(r, c)] = c;
    }
  }
}

void HalfStepProblem::scatter_hessian(const LocalTerm& t, double weight, double* values) const {
  if (weight == 0.0) return;
  for (int a = 0; a < 3 * t.points; ++a) {
    const int va = var_of(t.index[a / 3], a % 3);
    if (va < 0) continue;
    for (int b = 0; b < 3 * t.points; ++b) {
      const int vb = var_of(t.index[b / 3], b % 3);
      if (vb < 0 || vb > va) continue;
      const double h = t.hessian(a, b);
      if (h != 0.0) values[hess_pos(va, vb)] += weight * h;
    }
  }
}

// Why: a row's curvature times its multiplier is much of what makes the Lagrangian Hessian
// indefinite here (object and clearance rows bound a convex function from below, the
// heading cone is indefinite itself), with multipliers up to 1e10. Ipopt then corrects the
// inertia by adding delta_w I, up to 1e5 on lab-8, and crawls with steps of 1e-3. The
// nearest PSD matrix of each row's term (its negative eigenvalues set to zero) keeps the
// curvature that points inwards and drops the rest. Measured on lab-8's first half-step:
// feasible at iteration 44 instead of 162 (the objective's own curvature still needs
// corrections, in 75 of the first 100 iterations against 99).
void HalfStepProblem::scatter_convexified(const LocalTerm& t, double weight, double* values) const {
  if (weight == 0.0) return;
  LocalTerm convex = t;
  const auto project = [&](auto block) {
    using Block = decltype(block);
    Eigen::SelfAdjointEigenSolver<Block> eig;
    if constexpr (Block::RowsAtCompileTime == 3)
      eig.computeDirect(weight * block);
    else
      eig.compute(weight * block);
    return Block(eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() *
                 eig.eigenvectors().transpose());
  };
  switch (t.points) {
    case 1:
      convex.hessian.topLeftCorner<3, 3>() =
          project(Eigen::Matrix3d(t.hessian.topLeftCorner<3, 3>()));
      break;
    case 2:
      convex.hessian.topLeftCorner<6, 6>() =
          project(Eigen::Matrix<double, 6, 6>(t.hessian.topLeftCorner<6, 6>()));
      break;
    default:
      convex.hessian = project(Eigen::Matrix<double, 9, 9>(t.hessian));
      break;
  }
  scatter_hessian(convex, 1.0, values);
}

void HalfStepProblem::hessian_values(double obj_factor, const double* lambda,
                                     double* values) const {
  std::fill(values, values + hess_nnz_, 0.0);
  for_each_cost_term(
      [&](const LocalTerm& t, double weight) { scatter_hessian(t, obj_factor * weight, values); });
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (rows_[r].kind == Kind::kTurn) continue;  // linear
    if (s_.convexify_constraint_hessians)
      scatter_convexified(evaluate(rows_[r]), lambda[r], values);
    else
      scatter_hessian(evaluate(rows_[r]), lambda[r], values);
  }
}

double HalfStepProblem::max_violation() const { return worst_row().second; }

std::pair<int, double> HalfStepProblem::worst_row() const {
  double worst = 0.0;
  int which = -1;
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const Row& r = rows_[k];
    const double v = value(r);
    const double viol = std::max(r.lo - v, v - r.hi);
    if (viol > worst) {
      worst = viol;
      which = static_cast<int>(k);
    }
  }
  return {which, worst};
}

const char* to_string(HalfStepProblem::Kind k) {
  switch (k) {
    case HalfStepProblem::Kind::kStep:
      return "step length";
    case HalfStepProblem::Kind::kTurn:
      return "turn";
    case HalfStepProblem::Kind::kHeading:
      return "heading";
    case HalfStepProblem::Kind::kClearance:
      return "clearance";
    case HalfStepProblem::Kind::kSeparation:
      return "separation";
    case HalfStepProblem::Kind::kObject:
      return "object clearance";
    case HalfStepProblem::Kind::kCoverage:
      return "coverage";
    case HalfStepProblem::Kind::kChord:
      return "net chord clearance";
  }
  return "unknown";
}

}  // namespace duo::planner::internal
