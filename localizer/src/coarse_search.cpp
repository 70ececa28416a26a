#include "duo/localizer/coarse_search.hpp"

#include <algorithm>
#include <cmath>

namespace duo::localizer {

using core::Pose2;
using core::Vec2;

CoarseSearch::CoarseSearch(const ScanMatcher& matcher)
    : matcher_(matcher), config_(matcher.config().coarse) {}

std::vector<CoarseCandidate> CoarseSearch::candidates(std::span<const Vec2> points,
                                                      const Pose2& centre) const {
  std::vector<Vec2> scoring;
  for (std::size_t i = 0; i < points.size(); i += static_cast<std::size_t>(config_.decimation))
    scoring.push_back(points[i]);
  if (scoring.empty()) return {};

  const int nxy = static_cast<int>(std::floor(config_.window_xy / config_.step_xy + 1e-9));
  const int nphi = static_cast<int>(std::floor(config_.window_phi / config_.step_phi + 1e-9));
  const double inv_two_sigma2 = 1.0 / (2.0 * config_.sigma * config_.sigma);
  const core::DistanceField& field = matcher_.field();

  std::vector<CoarseCandidate> all;
  all.reserve(static_cast<std::size_t>((2 * nxy + 1) * (2 * nxy + 1) * (2 * nphi + 1)));
  std::vector<Vec2> rotated(scoring.size());
  for (int kphi = -nphi; kphi <= nphi; ++kphi) {
    const double phi = core::wrap_angle(centre.phi + kphi * config_.step_phi);
    const double c = std::cos(phi), s = std::sin(phi);
    for (std::size_t i = 0; i < scoring.size(); ++i) {
      const Vec2& p = scoring[i];
      rotated[i] = Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    }
    for (int kx = -nxy; kx <= nxy; ++kx) {
      for (int ky = -nxy; ky <= nxy; ++ky) {
        const Vec2 t(centre.x + kx * config_.step_xy, centre.y + ky * config_.step_xy);
        double sum = 0.0;
        for (const Vec2& p : rotated) {
          const double d = field.distance(p + t);
          sum += std::exp(-d * d * inv_two_sigma2);
        }
        all.push_back({{t.x(), t.y(), phi}, sum / static_cast<double>(scoring.size())});
      }
    }
  }
  std::sort(all.begin(), all.end(),
            [](const CoarseCandidate& a, const CoarseCandidate& b) { return a.score > b.score; });

  // Non-maximum suppression: a candidate next to a better one is the same basin.
  std::vector<CoarseCandidate> best;
  const double near_phi = 3 * config_.step_phi;
  for (const CoarseCandidate& candidate : all) {
    if (static_cast<int>(best.size()) >= config_.refine) break;
    const bool beside = std::any_of(best.begin(), best.end(), [&](const CoarseCandidate& b) {
      return (candidate.pose.position() - b.pose.position()).norm() < config_.separation &&
             std::abs(core::wrap_angle(candidate.pose.phi - b.pose.phi)) < near_phi;
    });
    if (!beside) best.push_back(candidate);
  }
  return best;
}

MatchResult CoarseSearch::search(std::span<const Vec2> points, const Pose2& centre) const {
  MatchResult best;
  bool first = true;
  for (const CoarseCandidate& candidate : candidates(points, centre)) {
    MatchResult refined = matcher_.match(points, candidate.pose);
    const bool better = refined.quality > best.quality ||
                        (refined.quality == best.quality && refined.rms < best.rms);
    if (first || better) best = refined;
    first = false;
  }
  if (first) best = matcher_.assess(points, centre);  // no points: nothing to search with
  return best;
}

MatchResult CoarseSearch::search(const ScanPoints& scan, const Pose2& centre) const {
  const std::vector<Vec2> positions = scan.positions();
  return search(positions, centre);
}

}  // namespace duo::localizer
