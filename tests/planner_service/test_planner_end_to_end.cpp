// End to end through plan(): `net.length: auto` on open-3 (docs/planner.md "Stage 4") and the
// baselines of Sec. IV-C (planner.expansion_cost none and fixed, docs/planner.md "Baselines of
// Sec. IV-C") on open-3 and corridor-6, against the U-shape of Eq. 8 (the paper's Fig. 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "duo/core/feasibility.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/planner.hpp"
#include "duo/planner/sweep.hpp"

namespace duo::planner {
namespace {

constexpr double kSeparationTolerance = 0.01;  // plan.md check 3 [m]

core::Scenario scenario(const std::string& name,
                        core::ExpansionCost expansion = core::ExpansionCost::kUShape) {
  core::Scenario s =
      core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/" + name + ".yaml");
  s.planner.expansion = expansion;  // as `duo plan --expansion` sets it
  core::validate_and_finish(s, name + ".yaml");
  return s;
}

std::vector<double> separations(const core::Plan& p) {
  std::vector<double> d;
  for (std::size_t i = 0; i < p.left.size() && i < p.right.size(); ++i) {
    d.push_back(std::hypot(p.left[i].x - p.right[i].x, p.left[i].y - p.right[i].y));
  }
  return d;
}

// What every plan that ran (ok or infeasible) holds, whatever its expansion cost.
void expect_planned(const core::Scenario& s, const core::Plan& p) {
  ASSERT_NE(p.status, core::PlanStatus::kError) << p.message;
  ASSERT_EQ(p.left.size(), p.right.size());
  ASSERT_GE(p.left.size(), 10u);
  const core::FeasibilityReport check = core::check_plan(s, p);
  EXPECT_EQ(check.feasible, p.status == core::PlanStatus::kOk);
  EXPECT_EQ(p.feasible, check.feasible);
  EXPECT_EQ(p.violations, check.violations);
  EXPECT_NEAR(p.cost.total, p.cost.smooth + p.cost.dist + p.cost.obs + p.cost.expansion,
              1e-9 * std::max(1.0, p.cost.total));
  EXPECT_DOUBLE_EQ(p.d_rest, 2.0 * p.net_length / std::numbers::pi);
  EXPECT_EQ(static_cast<int>(p.optimizer.half_steps.size()), s.planner.iterations);
}

TEST(PlannerEndToEnd, AutoNetLengthOnOpenThreeReturnsTheFeasibleLengthOfLeastTotal) {
  core::Scenario s = core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/open-3.yaml");
  s.net.length.reset();  // open-3 fixes 1.45 m; auto searches its net.search range
  core::validate_and_finish(s, "open-3.yaml");
  const core::Plan p = plan(s);
  ASSERT_EQ(p.status, core::PlanStatus::kOk) << p.message;
  EXPECT_TRUE(core::check_plan(s, p).feasible);
  expect_planned(s, p);

  // Every length tried is in net_search (sorted by length), inside the range; the sweep's
  // 5 points and its upper end among them.
  ASSERT_GE(p.net_search.size(), 5u);
  for (std::size_t k = 0; k < p.net_search.size(); ++k) {
    EXPECT_GE(p.net_search[k].net_length, s.net.search_min) << k;
    EXPECT_LE(p.net_search[k].net_length, s.net.search_max) << k;
    if (k > 0) {
      EXPECT_LT(p.net_search[k - 1].net_length, p.net_search[k].net_length) << k;
    }
  }
  EXPECT_DOUBLE_EQ(p.net_search.back().net_length, s.net.search_max);

  // Stage 4's rule: the feasible length whose net loses the fewest objects, then of least total
  // cost. On open-3 no length's net loses one, so it is the feasible length of least total.
  EXPECT_TRUE(objects_not_gathered(s, p).empty());
  const core::NetSearchEntry* best = nullptr;
  for (const core::NetSearchEntry& e : p.net_search) {
    if (e.feasible && (best == nullptr || e.total < best->total)) best = &e;
  }
  ASSERT_NE(best, nullptr);
  EXPECT_DOUBLE_EQ(p.net_length, best->net_length);
  EXPECT_DOUBLE_EQ(p.cost.total, best->total);
  EXPECT_DOUBLE_EQ(p.cost.dist, best->dist);
  // The search moved off the scenario's own 1.45 m to a length that costs less (2296.9
  // against 2828.3 on 2026-12-24): a search that always kept one sweep end would fail this.
  EXPECT_GT(p.net_length, p.net_search.front().net_length);
  EXPECT_LT(p.net_length, s.net.search_max);
  EXPECT_DOUBLE_EQ(p.d_min, core::separation_min(p.net_length, s.robot_radius));
}

class Baselines : public ::testing::TestWithParam<std::string> {};

// Baseline 1: no expansion cost, and of check 3's band only the collision bound d >= 2 r.
TEST_P(Baselines, NoneHasNoExpansionCostAndFailsAtMostTheSeparationCheck) {
  const core::Scenario s = scenario(GetParam(), core::ExpansionCost::kNone);
  const core::Plan p = plan(s);
  expect_planned(s, p);
  EXPECT_EQ(p.cost.expansion, 0.0);
  for (const double d : separations(p)) EXPECT_GE(d, 2.0 * s.robot_radius - kSeparationTolerance);
  // With no upper bound the robots may pull the net tighter than it is long: check 3, and
  // only check 3, may fail.
  for (const core::Violation& v : p.violations) {
    EXPECT_EQ(v.check, core::FeasibilityCheck::kSeparation) << v.detail;
  }
}

// Baseline 2: d held at d_rest by K3 (d - d_rest)^2, inside the band [d_min, d_max].
TEST_P(Baselines, FixedStaysInTheBandAndIsPricedByKThreeAboutTheRestSeparation) {
  const core::Scenario s = scenario(GetParam(), core::ExpansionCost::kFixed);
  const core::Plan p = plan(s);
  expect_planned(s, p);
  double sum = 0.0;
  for (const double d : separations(p)) {
    EXPECT_GE(d, p.d_min - kSeparationTolerance);
    EXPECT_LE(d, p.net_length + kSeparationTolerance);
    sum += s.planner.weights.K3 * (d - p.d_rest) * (d - p.d_rest);
  }
  // Eq. 8's term sits in each robot's objective, so the report counts it once per robot.
  EXPECT_NEAR(p.cost.expansion, 2.0 * s.planner.weights.a4 * sum, 1e-9 * p.cost.expansion);
  EXPECT_GT(p.cost.expansion, 0.0);  // the ends are at the scenario's separation, not d_rest
}

// Fig. 6 compares the distance cost (Eq. 9): the U-shape plans feasibly and travels less than
// Baseline 2 (on both scenarios at their own nets and at 0.8, 1.0 and 1.2 m, 2026-12-24).
// Not asserted: the paper's "Baseline 1 travels least" holds here at the scenarios' own nets
// but not on corridor-6 at 0.8-1.2 m, where the U-shape travels less; nor the totals, which
// price different expansion terms (Baseline 2's K3 = 1e7 dwarfs the rest).
TEST_P(Baselines, UShapeIsFeasibleAndTravelsLessThanFixedAsInFigSix) {
  const core::Scenario u_s = scenario(GetParam(), core::ExpansionCost::kUShape);
  const core::Scenario none_s = scenario(GetParam(), core::ExpansionCost::kNone);
  const core::Scenario fixed_s = scenario(GetParam(), core::ExpansionCost::kFixed);
  const core::Plan u = plan(u_s);
  const core::Plan none = plan(none_s);
  const core::Plan fixed = plan(fixed_s);
  ASSERT_EQ(u.status, core::PlanStatus::kOk) << u.message;
  ASSERT_NE(none.status, core::PlanStatus::kError) << none.message;
  ASSERT_NE(fixed.status, core::PlanStatus::kError) << fixed.message;
  // N comes from the baseline trajectory, which no expansion cost changes.
  EXPECT_EQ(none.left.size(), u.left.size());
  EXPECT_EQ(fixed.left.size(), u.left.size());
  EXPECT_LT(u.cost.dist, fixed.cost.dist);
}

INSTANTIATE_TEST_SUITE_P(OpenAndCorridor, Baselines, ::testing::Values("open-3", "corridor-6"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace duo::planner
