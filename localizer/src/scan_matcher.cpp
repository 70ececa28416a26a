#include "duo/localizer/scan_matcher.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "duo/common/config/fields.hpp"

namespace duo::localizer {

using core::Pose2;
using core::Vec2;
using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

//! The robust, truncated cost sum rho(min(|r|, gate)) at a pose and its Gauss-Newton normal
//! equations by iteratively reweighted least squares: H = sum w J^T J, b = sum w r J^T, w =
//! rho'(r) / r, 0 beyond the gate.
struct ScanMatcher::Normal {
  double cost{0.0};
  Matrix3 H{Matrix3::Zero()};
  Vector3 b{Vector3::Zero()};
  int used{0};
};

namespace {

//! rho(r) of the loss at scale k.
double loss(MatchLoss kind, double r, double k) {
  const double a = std::abs(r);
  if (kind == MatchLoss::kHuber) return a <= k ? 0.5 * r * r : k * (a - 0.5 * k);
  return 0.5 * k * k * std::log1p((r * r) / (k * k));
}

//! rho'(r) / r: the weight of the point in the reweighted least squares.
double weight(MatchLoss kind, double r, double k) {
  const double a = std::abs(r);
  if (kind == MatchLoss::kHuber) return a <= k ? 1.0 : k / a;
  return 1.0 / (1.0 + (r * r) / (k * k));
}

}  // namespace

ScanMatcher::ScanMatcher(const core::DistanceField& field, MatcherConfig config)
    : field_(field), config_(std::move(config)) {
  config::validate(config_, "scan matcher", "matcher");
}

ScanMatcher::Normal ScanMatcher::evaluate(std::span<const Vec2> points, const Pose2& pose,
                                          double gate) const {
  Normal n;
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const double k = config_.loss_scale;
  const double truncated = loss(config_.loss, gate, k);
  for (const Vec2& p : points) {
    const Vec2 rotated(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    Vec2 g;
    const double r = field_.distance(rotated + Vec2(pose.x, pose.y), &g);
    if (std::abs(r) >= gate) {
      n.cost += truncated;
      continue;
    }
    // d(map point)/d phi = (-rotated.y, rotated.x); the residual's is the gradient along it.
    const Vector3 J(g.x(), g.y(), -g.x() * rotated.y() + g.y() * rotated.x());
    const double w = weight(config_.loss, r, k);
    n.cost += loss(config_.loss, r, k);
    n.H.noalias() += w * J * J.transpose();
    n.b.noalias() += w * r * J;
    ++n.used;
  }
  return n;
}

MatchResult ScanMatcher::match(std::span<const Vec2> points, const Pose2& initial) const {
  Pose2 pose = initial;
  double gate = std::max(config_.initial_gate, config_.outlier_gate);
  Normal at = evaluate(points, pose, gate);
  double lambda = 1e-4;
  int iterations = 0;
  bool converged = false;
  while (iterations < config_.max_iterations) {
    ++iterations;
    if (at.used < 3) break;  // nothing left to fit
    Matrix3 A = at.H;
    A.diagonal() += lambda * at.H.diagonal() + Vector3::Constant(1e-9);
    const Vector3 step = -A.ldlt().solve(at.b);
    const Pose2 candidate{pose.x + step.x(), pose.y + step.y(),
                          core::wrap_angle(pose.phi + step.z())};
    Normal next = evaluate(points, candidate, gate);
    const bool small = std::abs(step.x()) < config_.step_tolerance &&
                       std::abs(step.y()) < config_.step_tolerance &&
                       std::abs(step.z()) < config_.step_tolerance;
    if (next.cost <= at.cost) {
      pose = candidate;
      at = std::move(next);
      lambda = std::max(lambda / 10, 1e-9);
    } else {
      lambda *= 10;
    }
    const bool at_final_gate = gate <= config_.outlier_gate;
    if (small && at_final_gate) {
      converged = true;
      break;
    }
    if (lambda > 1e8) break;  // no step lowers the cost: at a minimum we cannot refine
    if (!at_final_gate) {
      gate = std::max(gate / 2, config_.outlier_gate);
      at = evaluate(points, pose, gate);
    }
  }
  MatchResult result = measure(points, pose);
  result.iterations = iterations;
  result.converged = (converged || lambda > 1e8) && gate <= config_.outlier_gate &&
                     result.points_used >= config_.min_points;
  return result;
}

MatchResult ScanMatcher::match(const ScanPoints& scan, const Pose2& initial) const {
  const std::vector<Vec2> positions = scan.positions();
  return match(positions, initial);
}

MatchResult ScanMatcher::assess(std::span<const Vec2> points, const Pose2& pose) const {
  return measure(points, pose);
}

MatchResult ScanMatcher::measure(std::span<const Vec2> points, const Pose2& pose) const {
  MatchResult out;
  out.pose = pose;
  out.points_given = static_cast<int>(points.size());
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const double k = config_.loss_scale;
  Matrix3 weighted = Matrix3::Zero(), information = Matrix3::Zero();
  double weighted_squares = 0.0, squares = 0.0;
  int behind = 0;
  for (const Vec2& p : points) {
    const Vec2 rotated(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    Vec2 g;
    const double r = field_.distance(rotated + Vec2(pose.x, pose.y), &g);
    if (std::abs(r) <= config_.inlier_band) ++out.inliers;
    if (r < -config_.inlier_band) ++behind;
    if (std::abs(r) >= config_.outlier_gate) continue;
    const Vector3 J(g.x(), g.y(), -g.x() * rotated.y() + g.y() * rotated.x());
    const double w = weight(config_.loss, r, k);
    weighted.noalias() += w * J * J.transpose();
    information.noalias() += J * J.transpose();
    weighted_squares += w * r * r;
    squares += r * r;
    ++out.points_used;
  }
  if (out.points_given > 0) {
    out.quality = static_cast<double>(out.inliers) / out.points_given;
    out.behind_walls = static_cast<double>(behind) / out.points_given;
  }
  if (out.points_used == 0) return out;
  out.rms = std::sqrt(squares / out.points_used);
  const Matrix3 per_point = information / out.points_used;
  const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(per_point);
  out.min_eigenvalue = eigen.eigenvalues()(0);
  out.weakest = eigen.eigenvectors().col(0);
  out.translation_constraint =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(per_point.topLeftCorner<2, 2>())
          .eigenvalues()(0);
  if (out.points_used > 3) {
    const double sigma2 =
        std::max(weighted_squares / (out.points_used - 3), config_.min_sigma * config_.min_sigma);
    // A tiny prior keeps a degenerate direction finite: its variance comes out huge, as it is.
    const Matrix3 regular = weighted + 1e-9 * Matrix3::Identity();
    out.covariance = sigma2 * regular.ldlt().solve(Matrix3::Identity());
  }
  return out;
}

}  // namespace duo::localizer
