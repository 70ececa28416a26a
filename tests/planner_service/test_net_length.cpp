// Stage 4: the net-length search on a known cost curve.
#include <gtest/gtest.h>

#include <cmath>

#include "duo/planner/net_length.hpp"

namespace duo::planner {
namespace {

TEST(NetLengthSearch, FindsTheMinimumOfAUnimodalCurve) {
  int calls = 0;
  auto eval = [&](const std::vector<double>& lengths) {
    std::vector<NetTrial> out;
    for (double d : lengths) {
      ++calls;
      out.push_back({d, 100 + 50 * (d - 2.32) * (d - 2.32), true});
    }
    return out;
  };
  const auto trials = search_net_length(0.8, 3.5, NetSearchOptions{}, eval);
  EXPECT_EQ(static_cast<int>(trials.size()), calls);
  const int b = best_trial(trials);
  ASSERT_GE(b, 0);
  EXPECT_NEAR(trials[b].net_length, 2.32, 0.2);
  EXPECT_GE(trials.size(), 4u);
}

TEST(NetLengthSearch, PrefersFeasibleLengths) {
  auto eval = [](const std::vector<double>& lengths) {
    std::vector<NetTrial> out;
    for (double d : lengths) out.push_back({d, d, d > 2.0});  // cheapest ones are infeasible
    return out;
  };
  const auto trials = search_net_length(1.0, 3.0, NetSearchOptions{}, eval);
  const int b = best_trial(trials);
  EXPECT_TRUE(trials[b].feasible);
  EXPECT_GT(trials[b].net_length, 2.0);
}

TEST(NetLengthSearch, AmongFeasibleLengthsPrefersTheOneWhoseNetLosesFewestObjects) {
  std::vector<NetTrial> trials = {{1.0, 100.0, true, 0.0, 2},
                                  {1.5, 300.0, true, 0.0, 0},
                                  {2.0, 200.0, true, 0.0, 0},
                                  {2.5, 50.0, false, 1.0, 0}};
  EXPECT_EQ(best_trial(trials), 2);  // no object lost, and cheaper than 1.5 m
  trials[2].lost = 1;
  EXPECT_EQ(best_trial(trials), 1);
  trials[1].feasible = trials[2].feasible = false;
  EXPECT_EQ(best_trial(trials), 0);  // a feasible plan, whatever its net loses, beats none
}

TEST(NetLengthSearch, RefusesABadRange) {
  auto eval = [](const std::vector<double>& l) { return std::vector<NetTrial>(l.size()); };
  EXPECT_THROW(search_net_length(2.0, 1.0, NetSearchOptions{}, eval), std::invalid_argument);
  NetSearchOptions o;
  o.sweep_points = 1;
  EXPECT_THROW(search_net_length(1.0, 2.0, o, eval), std::invalid_argument);
  EXPECT_EQ(best_trial({}), -1);
}

}  // namespace
}  // namespace duo::planner
