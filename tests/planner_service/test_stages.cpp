// The planner's stages one at a time (stages.hpp), on open-3 at its own net length: what each
// stage hands the next, without running the ones after it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "duo/core/distance_field.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/core/scenario.hpp"
#include "length_context.hpp"
#include "stages.hpp"

namespace duo::planner::internal {
namespace {

struct Stages : ::testing::Test {
  core::Scenario scenario =
      core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/open-3.yaml");
  core::DistanceField field{scenario.grid};
  StageInputs in{scenario, field};
  LengthContext context = make_length_context(scenario, 1.45);

  static core::Vec2 midpoint(const core::Pose2& a, const core::Pose2& b) {
    return 0.5 * (a.position() + b.position());
  }
};

TEST_F(Stages, TheLengthContextHoldsTheNetsBandAndEveryStagesOptions) {
  EXPECT_DOUBLE_EQ(context.net_length, 1.45);
  EXPECT_DOUBLE_EQ(context.d_min, core::separation_min(1.45, scenario.robot_radius));
  EXPECT_DOUBLE_EQ(context.d_rest, 2.0 * 1.45 / std::numbers::pi);
  // The offsets keep inside the band, a little inside the optimiser's rows.
  EXPECT_GT(context.offsets.separation_min, context.d_min);
  EXPECT_LT(context.offsets.separation_max, 1.45);
  EXPECT_DOUBLE_EQ(context.optimizer.net_length, 1.45);
  EXPECT_EQ(context.optimizer.iterations, scenario.planner.iterations);
  EXPECT_GE(context.centerline.clearance_min, scenario.robot_radius);
}

TEST_F(Stages, TheCenterlineRunsFromTheStartMidpointToTheGoalMidpoint) {
  const Centerline c = centerline_stage(in, context);
  ASSERT_GE(c.polyline.size(), 2u);
  EXPECT_LT((c.polyline.front() - midpoint(scenario.start_left, scenario.start_right)).norm(),
            1e-9);
  EXPECT_LT((c.polyline.back() - midpoint(scenario.goal_left, scenario.goal_right)).norm(), 1e-9);
  EXPECT_EQ(c.visit_order.size(), scenario.circles.size());
  EXPECT_NEAR(c.length, polyline_length(c.polyline), 1e-9);
}

TEST_F(Stages, PlacingTimesTheScenariosNPointsAlongTheFinePath) {
  scenario.planner.N = 120;  // open-3 leaves N to auto
  const Route r = place_stage(in, context, centerline_stage(in, context), 2000);
  ASSERT_EQ(static_cast<int>(r.picks.size()), *scenario.planner.N);
  EXPECT_EQ(r.fine.left.size(), r.fine.right.size());
  EXPECT_DOUBLE_EQ(r.picks.front(), 0.0);
  EXPECT_DOUBLE_EQ(r.picks.back(), static_cast<double>(r.fine.left.size() - 1));
  for (std::size_t i = 1; i < r.picks.size(); ++i) EXPECT_LT(r.picks[i - 1], r.picks[i]) << i;
}

TEST_F(Stages, PlacingRefusesAPathNeedingMorePointsThanTheLimitAsABaselineError) {
  ASSERT_FALSE(scenario.planner.N) << "open-3 leaves N to auto: about 100 points";
  try {
    place_stage(in, context, centerline_stage(in, context), 50);
    FAIL() << "no StageError";
  } catch (const StageError& e) {
    EXPECT_EQ(e.stage(), Stage::kBaseline);
    EXPECT_NE(std::string(e.what()).find("baseline: the path needs N = "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("limit of 50"), std::string::npos) << e.what();
  }
}

TEST_F(Stages, TheBaselineEndsExactlyAtTheScenariosPoses) {
  scenario.planner.N = 120;
  const DuoPath b =
      baseline_stage(in, place_stage(in, context, centerline_stage(in, context), 2000));
  ASSERT_EQ(static_cast<int>(b.left.size()), *scenario.planner.N);
  ASSERT_EQ(b.left.size(), b.right.size());
  const auto at = [](const State& s, const core::Pose2& p) {
    return s[0] == p.x && s[1] == p.y && std::abs(core::wrap_angle(s[2] - p.phi)) < 1e-12;
  };
  EXPECT_TRUE(at(b.left.front(), scenario.start_left));
  EXPECT_TRUE(at(b.right.front(), scenario.start_right));
  EXPECT_TRUE(at(b.left.back(), scenario.goal_left));
  EXPECT_TRUE(at(b.right.back(), scenario.goal_right));
  // Headings unwrapped along each path: no jump of 2 pi between neighbours.
  for (std::size_t i = 1; i < b.left.size(); ++i) {
    EXPECT_LT(std::abs(b.left[i][2] - b.left[i - 1][2]), std::numbers::pi) << i;
  }
}

TEST_F(Stages, NoHalfStepsReturnsTheBaselineAndTheCheckJudgesIt) {
  const DuoPath b =
      baseline_stage(in, place_stage(in, context, centerline_stage(in, context), 2000));
  context.optimizer.iterations = 0;
  const OptimizerResult r = optimize_stage(in, context, b, {});
  EXPECT_EQ(r.path.left, b.left);
  EXPECT_EQ(r.path.right, b.right);
  EXPECT_TRUE(r.summary.half_steps.empty());

  const core::Plan plan = check_stage(in, context, r.path, r.summary, "");
  EXPECT_EQ(plan.scenario, scenario.name);
  EXPECT_EQ(plan.net_length, 1.45);
  EXPECT_EQ(plan.feasible, core::check_plan(scenario, plan).feasible);
  EXPECT_EQ(plan.status, plan.feasible ? core::PlanStatus::kOk : core::PlanStatus::kInfeasible);
  EXPECT_NEAR(plan.cost.total,
              plan.cost.smooth + plan.cost.dist + plan.cost.obs + plan.cost.expansion, 1e-9);
  EXPECT_EQ(path_infeasibility(in, context, r.path).checks, infeasibility(plan.violations));
}

TEST_F(Stages, AnObjectTheNetWouldLoseCountsAfterTheChecks) {
  const DuoPath b =
      baseline_stage(in, place_stage(in, context, centerline_stage(in, context), 2000));
  // An object 0.1 m behind the goal's chord: the robots' chord passes over it on the way in
  // (check 6), the net's opening, 0.205 m behind the robots, never does.
  core::Scenario extra = scenario;
  const core::Pose2& g = scenario.goal_left;
  core::ObjectSpec o;
  o.position = midpoint(scenario.goal_left, scenario.goal_right) -
               0.1 * core::Vec2(std::cos(g.phi), std::sin(g.phi));
  extra.objects.push_back(o);
  const StageInputs with_it{extra, field};
  const core::Plan plan = check_stage(with_it, context, b, {}, "");
  for (const core::Violation& v : plan.violations)
    EXPECT_NE(v.check, core::FeasibilityCheck::kGathering) << v.detail;
  const PathScore score = path_infeasibility(with_it, context, b);
  EXPECT_EQ(score.checks, infeasibility(plan.violations));
  EXPECT_EQ(score.lost, path_infeasibility(in, context, b).lost + 1);
  // A failed check outweighs any number of lost objects; with the checks equal, fewer lost wins.
  EXPECT_LT((PathScore{0.0, 5}), (PathScore{1.0, 0}));
  EXPECT_LT((PathScore{1.0, 0}), (PathScore{1.0, 1}));
}

TEST_F(Stages, AnInfeasiblePlansMessageNamesItsFirstFailedCheckAndTheNote) {
  DuoPath b = baseline_stage(in, place_stage(in, context, centerline_stage(in, context), 2000));
  b.left[10][0] += 1.0;  // two steps far longer than the limit
  const core::Plan plan = check_stage(in, context, b, {}, "half-step 3 (left): restoration failed");
  ASSERT_EQ(plan.status, core::PlanStatus::kInfeasible);
  EXPECT_NE(plan.message.find("fails"), std::string::npos) << plan.message;
  EXPECT_NE(plan.message.find(core::to_string(plan.violations.front().check)), std::string::npos)
      << plan.message;
  EXPECT_NE(plan.message.find("; half-step 3 (left): restoration failed"), std::string::npos)
      << plan.message;
}

TEST(StageInfeasibility, AnObjectLeftBehindWeighsAsMuchAsAHundredOtherFailures) {
  using core::FeasibilityCheck;
  EXPECT_EQ(infeasibility({}), 0.0);
  EXPECT_EQ(infeasibility({{FeasibilityCheck::kSteps, "left", 3, ""},
                           {FeasibilityCheck::kHeading, "right", 4, ""}}),
            2.0);
  EXPECT_EQ(infeasibility({{FeasibilityCheck::kGathering, std::nullopt, 0, ""}}), 100.0);
}

}  // namespace
}  // namespace duo::planner::internal
