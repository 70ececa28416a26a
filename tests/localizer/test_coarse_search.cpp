// The coarse search on every shipped map: a start 0.25 m / 25 degrees off (beyond what the
// matcher alone is asked to recover) comes back within 1 cm / 0.5 degree; the candidates are
// the window's, best first and apart; no points is no match.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <numbers>
#include <random>

#include "duo/localizer/coarse_search.hpp"
#include "duo/localizer/scan_matcher.hpp"
#include "shipped_maps.hpp"
#include "synthetic_scan.hpp"

namespace {

using duo::core::Pose2;
using duo::core::Vec2;
using duo::localizer::CoarseSearch;
using duo::localizer::MatcherConfig;
using duo::localizer::MatchResult;
using duo::localizer::ScanMatcher;
using namespace duo::test;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStart = 1000.0;

std::vector<Vec2> standing_points(const ShippedMap& map, const Pose2& truth, std::mt19937& rng) {
  const auto rev = synthetic_revolution(map.scenario.grid, standing(truth), kStart, {}, rng);
  const auto odometry = odometry_of(standing(truth), kStart - 0.1, kStart + 0.3);
  return duo::localizer::scan_points(rev, ScanOptions{}.scanner, odometry, rev.end_time())
      .positions();
}

TEST(CoarseSearch, RecoversA25cm25DegreeStartOnEveryShippedMap) {
  ASSERT_GE(shipped_maps().size(), 5u);
  for (const auto& map : shipped_maps()) {
    std::mt19937 rng{31};
    const ScanMatcher matcher(map->field, MatcherConfig{});
    const CoarseSearch search(matcher);
    const int n = 30;
    int good = 0;
    double slowest = 0;
    for (const Pose2& truth : free_poses(map->field, n, map->scenario.robot_radius, rng)) {
      const auto points = standing_points(*map, truth, rng);
      const Pose2 start = offset(truth, 0.25, 25 * kDeg, rng);
      const auto t0 = std::chrono::steady_clock::now();
      const MatchResult r = search.search(points, start);
      slowest = std::max(
          slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (position_error(r.pose, truth) <= 0.01 && heading_error(r.pose, truth) <= 0.5 * kDeg &&
          r.converged) {
        ++good;
      } else {
        std::cout << map->name << ": truth (" << truth.x << ", " << truth.y << ", "
                  << truth.phi / kDeg << " deg) found (" << r.pose.x << ", " << r.pose.y << ", "
                  << r.pose.phi / kDeg << " deg), quality " << r.quality << "\n";
      }
    }
    // Timing is reported, not asserted: the benchmark (bench_localizer) measures it.
    std::cout << map->name << ": " << good << "/" << n << " recovered, slowest search "
              << slowest * 1000 << " ms\n";
    EXPECT_GE(good, n * 95 / 100) << map->name;
  }
}

TEST(CoarseSearch, CandidatesLieInTheWindowBestFirstAndApart) {
  const ShippedMap& lab = *shipped_maps()[1];
  ASSERT_EQ(lab.name, "lab-8");
  const ScanMatcher matcher(lab.field, MatcherConfig{});
  const CoarseSearch search(matcher);
  std::mt19937 rng{37};
  const Pose2 truth{1.2, 1.6, 0.3};
  const Pose2 centre{1.4, 1.5, 0.0};
  const auto candidates = search.candidates(standing_points(lab, truth, rng), centre);
  const auto& c = MatcherConfig{}.coarse;
  ASSERT_EQ(candidates.size(), static_cast<std::size_t>(c.refine));
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Pose2& p = candidates[i].pose;
    EXPECT_LE(std::abs(p.x - centre.x), c.window_xy + 1e-9);
    EXPECT_LE(std::abs(p.y - centre.y), c.window_xy + 1e-9);
    EXPECT_LE(std::abs(duo::core::wrap_angle(p.phi - centre.phi)), c.window_phi + 1e-9);
    if (i > 0) {
      EXPECT_LE(candidates[i].score, candidates[i - 1].score);
    }
    for (std::size_t j = 0; j < i; ++j) {
      const Pose2& q = candidates[j].pose;
      EXPECT_TRUE(position_error(p, q) >= c.separation ||
                  heading_error(p, q) >= 3 * c.step_phi - 1e-9);
    }
  }
  // The best is the grid's nearest to the truth: within a grid step.
  EXPECT_LE(position_error(candidates[0].pose, truth), c.step_xy);
  EXPECT_LE(heading_error(candidates[0].pose, truth), 2 * c.step_phi);
  EXPECT_GT(candidates[0].score, 0.6);

  // No points: no candidates, and the search says it found nothing.
  EXPECT_TRUE(search.candidates(std::vector<Vec2>{}, centre).empty());
  const MatchResult none = search.search(std::vector<Vec2>{}, centre);
  EXPECT_FALSE(none.converged);
  EXPECT_EQ(none.quality, 0.0);
}

}  // namespace
