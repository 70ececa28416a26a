#pragma once
// The coarse search: where in a window around a pose guess a scan fits the map best, for when
// the guess is too far off for the matcher alone (the start, from the plan's start pose, and
// relocalisation). A grid of candidate poses scored by a likelihood on the distance field, the
// best few refined by the matcher.

#include <span>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/localizer/matcher_config.hpp"
#include "duo/localizer/scan_matcher.hpp"
#include "duo/localizer/scan_points.hpp"

namespace duo::localizer {

struct CoarseCandidate {
  core::Pose2 pose;
  double score{0.0};  // mean over the scoring points of exp(-d^2 / (2 sigma^2)): 0..1
};

class CoarseSearch {
 public:
  //! Keeps a reference to `matcher` (and so to its field); its config's `coarse` part is the
  //! search's.
  explicit CoarseSearch(const ScanMatcher& matcher);
  explicit CoarseSearch(ScanMatcher&&) = delete;  // it would dangle

  //! The best of the refined candidates around `centre`: the highest quality, then the
  //! lowest RMS. Its `iterations` are the refinement's.
  MatchResult search(std::span<const core::Vec2> points_in_base, const core::Pose2& centre) const;
  MatchResult search(const ScanPoints& scan, const core::Pose2& centre) const;

  //! The grid's best candidates, best first, at most `refine` of them, no two closer than
  //! `separation` in position and 3 heading steps in heading.
  std::vector<CoarseCandidate> candidates(std::span<const core::Vec2> points_in_base,
                                          const core::Pose2& centre) const;

 private:
  const ScanMatcher& matcher_;
  CoarseSearchConfig config_;
};

}  // namespace duo::localizer
