// Benchmarks of tetherduo::core: distance field build and queries, scenario reading and the
// feasibility checks. Prints google-benchmark's table.
#include <benchmark/benchmark.h>

#include <random>

#include "duo/core/distance_field.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/core/scenario.hpp"

namespace {

using duo::core::Vec2;

const duo::core::Scenario& lab() {
  static const auto s = duo::core::load_scenario(DUO_SOURCE_DIR "/scenarios/lab-8.yaml");
  return s;
}

// A room of `side` metres at 5 cm with scattered boxes.
duo::core::OccupancyGrid big_grid(double side) {
  const int cells = static_cast<int>(side / 0.05);
  duo::core::OccupancyGrid g(cells, cells, 0.05);
  std::mt19937 rng{5};
  std::uniform_real_distribution<double> u(0, side);
  for (int k = 0; k < static_cast<int>(side * side / 4); ++k)
    g.paint_box(Vec2(u(rng), u(rng)), Vec2(0.3, 0.5));
  return g;
}

void BM_DistanceFieldBuild_Lab8(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(duo::core::DistanceField(lab().grid));
}
BENCHMARK(BM_DistanceFieldBuild_Lab8)->Unit(benchmark::kMicrosecond);

void BM_DistanceFieldBuild_Square(benchmark::State& state) {
  const auto g = big_grid(static_cast<double>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(duo::core::DistanceField(g));
  state.SetLabel(std::to_string(g.width()) + "x" + std::to_string(g.height()) + " cells");
}
BENCHMARK(BM_DistanceFieldBuild_Square)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

template <bool kGradient>
void BM_DistanceQuery(benchmark::State& state) {
  const duo::core::DistanceField df(lab().grid);
  std::mt19937 rng{1};
  std::uniform_real_distribution<double> ux(0, 5), uy(0, 3.5);
  std::vector<Vec2> points(4096);
  for (auto& p : points) p = Vec2(ux(rng), uy(rng));
  std::size_t i = 0;
  Vec2 g;
  for (auto _ : state) {
    const Vec2& p = points[i++ & 4095];
    benchmark::DoNotOptimize(kGradient ? df.distance(p, &g) : df.distance(p));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DistanceQuery<false>)->Name("BM_DistanceQuery_Value");
BENCHMARK(BM_DistanceQuery<true>)->Name("BM_DistanceQuery_ValueAndGradient");

void BM_LoadScenario_Lab8(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(duo::core::load_scenario(DUO_SOURCE_DIR "/scenarios/lab-8.yaml"));
  }
}
BENCHMARK(BM_LoadScenario_Lab8)->Unit(benchmark::kMicrosecond);

void BM_LoadScenario_Mapped5(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(duo::core::load_scenario(DUO_SOURCE_DIR "/scenarios/mapped-5.yaml"));
  }
}
BENCHMARK(BM_LoadScenario_Mapped5)->Unit(benchmark::kMicrosecond);

void BM_CheckPlan_Lab8_N200(benchmark::State& state) {
  const auto& s = lab();
  duo::core::Plan p;
  p.net_length = 1.45;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double f = i / double(n - 1);
    p.left.push_back(
        {0.2 * i, s.start_left.x + f * (s.goal_left.x - s.start_left.x), s.start_left.y, 0});
    p.right.push_back(
        {0.2 * i, s.start_right.x + f * (s.goal_right.x - s.start_right.x), s.start_right.y, 0});
  }
  for (auto _ : state) benchmark::DoNotOptimize(duo::core::check_plan(s, p));
}
BENCHMARK(BM_CheckPlan_Lab8_N200)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
