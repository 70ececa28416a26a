// Benchmarks of scan matching on lab-8's map with synthetic revolutions (360 readings, 1 cm
// noise) from random free poses: a revolution to points (undistorted), one match from
// 10 cm / 10 degrees off, one coarse search from 0.25 m / 25 degrees off. Prints google-
// benchmark's table; the counters give the points and iterations per match.
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/localizer/coarse_search.hpp"
#include "duo/localizer/scan_matcher.hpp"
#include "duo/localizer/scan_points.hpp"
#include "synthetic_scan.hpp"

namespace {

using duo::core::Pose2;
using duo::core::Vec2;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStart = 1000.0;

struct Case {
  Pose2 truth, start_fine, start_coarse;
  duo::localizer::Revolution revolution;
  std::vector<Vec2> points;
};

struct Lab {
  duo::core::Scenario scenario = duo::core::load_scenario(DUO_SOURCE_DIR "/scenarios/lab-8.yaml");
  duo::core::DistanceField field{scenario.grid};
  duo::localizer::OdometryHistory odometry =
      duo::test::odometry_of(duo::test::standing(Pose2{}), kStart - 0.1, kStart + 0.3);
  std::vector<Case> cases;

  Lab() {
    std::mt19937 rng{1};
    for (const Pose2& truth : duo::test::free_poses(field, 64, scenario.robot_radius, rng)) {
      Case c{truth,
             duo::test::offset(truth, 0.10, 10 * kDeg, rng),
             duo::test::offset(truth, 0.25, 25 * kDeg, rng),
             {},
             {}};
      c.revolution = duo::test::synthetic_revolution(scenario.grid, duo::test::standing(truth),
                                                     kStart, {}, rng);
      c.points = duo::localizer::scan_points(c.revolution, duo::test::ScanOptions{}.scanner,
                                             odometry, c.revolution.end_time())
                     .positions();
      cases.push_back(std::move(c));
    }
  }
};

const Lab& lab() {
  static const Lab l;
  return l;
}

void BM_ScanPoints_Undistorted(benchmark::State& state) {
  const Lab& l = lab();
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = l.cases[i++ % l.cases.size()];
    benchmark::DoNotOptimize(duo::localizer::scan_points(
        c.revolution, duo::test::ScanOptions{}.scanner, l.odometry, c.revolution.end_time()));
  }
}
BENCHMARK(BM_ScanPoints_Undistorted)->Unit(benchmark::kMicrosecond);

void BM_Match_10cm10deg(benchmark::State& state) {
  const Lab& l = lab();
  const duo::localizer::ScanMatcher matcher(l.field, {});
  std::size_t i = 0;
  double points = 0, iterations = 0, runs = 0;
  for (auto _ : state) {
    const Case& c = l.cases[i++ % l.cases.size()];
    const auto r = matcher.match(c.points, c.start_fine);
    points += r.points_given;
    iterations += r.iterations;
    ++runs;
  }
  state.counters["points"] = points / runs;
  state.counters["iterations"] = iterations / runs;
}
BENCHMARK(BM_Match_10cm10deg)->Unit(benchmark::kMicrosecond);

void BM_Match_FromTruth(benchmark::State& state) {
  // The localiser's every revolution: the odometry's prediction is within a few cm.
  const Lab& l = lab();
  const duo::localizer::ScanMatcher matcher(l.field, {});
  std::size_t i = 0;
  double iterations = 0, runs = 0;
  for (auto _ : state) {
    const Case& c = l.cases[i++ % l.cases.size()];
    iterations += matcher.match(c.points, c.truth).iterations;
    ++runs;
  }
  state.counters["iterations"] = iterations / runs;
}
BENCHMARK(BM_Match_FromTruth)->Unit(benchmark::kMicrosecond);

void BM_CoarseSearch_25cm25deg(benchmark::State& state) {
  const Lab& l = lab();
  const duo::localizer::ScanMatcher matcher(l.field, {});
  const duo::localizer::CoarseSearch search(matcher);
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = l.cases[i++ % l.cases.size()];
    benchmark::DoNotOptimize(search.search(c.points, c.start_coarse));
  }
}
BENCHMARK(BM_CoarseSearch_25cm25deg)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
