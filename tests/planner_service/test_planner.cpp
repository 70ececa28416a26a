// The top-level plan(): statuses, checks, determinism, concurrency, cancellation, limits.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "duo/core/feasibility.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/cost_report.hpp"
#include "duo/planner/planner.hpp"

namespace duo::planner {
namespace {

core::Scenario scenario(const std::string& name) {
  return core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/" + name + ".yaml");
}

TEST(Planner, OpenThreePlansOkAndPassesEveryCheck) {
  const core::Scenario s = scenario("open-3");
  const core::Plan p = plan(s);
  ASSERT_EQ(p.status, core::PlanStatus::kOk) << p.message;
  EXPECT_TRUE(p.feasible);
  EXPECT_TRUE(p.violations.empty());
  EXPECT_TRUE(core::check_plan(s, p).feasible);
  EXPECT_EQ(p.left.size(), p.right.size());
  EXPECT_DOUBLE_EQ(p.net_length, 1.45);
  EXPECT_DOUBLE_EQ(p.d_min, 0.42);
  EXPECT_TRUE(p.net_search.empty());
  EXPECT_NEAR(p.cost.total, p.cost.smooth + p.cost.dist + p.cost.obs + p.cost.expansion, 1e-6);
  EXPECT_GT(p.cost.dist, 0.0);
  // No robot near an obstacle; a robot may graze a circle's safety margin by up to 1 cm
  // (OptimizerMargins::object_extra), which Eq. 6 prices at K2 times its square: tiny.
  EXPECT_LT(p.cost.obs, 1e-3);
  EXPECT_GT(p.timing.total, 0.0);
  EXPECT_DOUBLE_EQ(p.left[1].t, s.planner.step_time);
  // The terms of any plan's paths (a mission's driven ones) are the plan's own for its own.
  const core::CostTerms again = evaluate_plan_costs(p, s);
  EXPECT_NEAR(again.total, p.cost.total, 1e-9 * p.cost.total);
  EXPECT_NEAR(again.smooth, p.cost.smooth, 1e-9);
  EXPECT_NEAR(again.dist, p.cost.dist, 1e-9 * p.cost.dist);
  EXPECT_NEAR(again.expansion, p.cost.expansion, 1e-9 * (1 + p.cost.expansion));
  core::Plan shifted = p;  // a robot that drove 5 cm wide of a point costs more distance
  shifted.left[5].y += 0.05;
  EXPECT_GT(evaluate_plan_costs(shifted, s).total, p.cost.total);
  shifted.left.pop_back();
  EXPECT_THROW(evaluate_plan_costs(shifted, s), std::invalid_argument);
}

TEST(Planner, LabEightPlansOkWithItsTwoHundredPointsAndCoversThePinchedObject) {
  // Object 3 sits 0.36 m below an obstacle that touches the wall: only a cover detour (one
  // robot into the pocket beyond it) gets the chord over it.
  core::Scenario s = scenario("lab-8");
  s.net.length = 1.45;  // the paper's net; the scenario's own auto is the slow case (bench)
  const core::Plan p = plan(s);
  ASSERT_EQ(p.status, core::PlanStatus::kOk) << p.message;
  EXPECT_EQ(p.left.size(), 200u);
  EXPECT_TRUE(core::check_plan(s, p).feasible);
}

TEST(Planner, PaperSimPlansOkAtThePapersNetLength) {
  core::Scenario s = scenario("paper-sim");
  s.net.length = 2.32;
  const core::Plan p = plan(s);
  ASSERT_EQ(p.status, core::PlanStatus::kOk) << p.message;
  EXPECT_TRUE(core::check_plan(s, p).feasible);
}

TEST(Planner, CorridorPlansOkThroughTheDoorway) {
  const core::Scenario s = scenario("corridor-6");
  const core::Plan p = plan(s);
  ASSERT_EQ(p.status, core::PlanStatus::kOk) << p.message;
  EXPECT_TRUE(core::check_plan(s, p).feasible);
}

TEST(Planner, SameScenarioSamePlanAlsoConcurrently) {
  const core::Scenario s = scenario("open-3");
  const core::Plan first = plan(s);
  core::Plan a, b;
  std::thread ta([&] { a = plan(s); });
  std::thread tb([&] { b = plan(s); });
  ta.join();
  tb.join();
  for (const core::Plan* p : {&a, &b}) {
    EXPECT_EQ(p->left, first.left);
    EXPECT_EQ(p->right, first.right);
    EXPECT_EQ(p->cost, first.cost);
  }
}

TEST(Planner, ReportsProgressThroughTheStages) {
  std::vector<Stage> seen;
  PlanRequestOptions o;
  o.on_progress = [&](const Progress& p) {
    if (seen.empty() || seen.back() != p.stage) seen.push_back(p.stage);
    EXPECT_GE(p.elapsed_s, 0.0);
  };
  const core::Plan p = plan(scenario("open-3"), o);
  ASSERT_EQ(p.status, core::PlanStatus::kOk);
  ASSERT_GE(seen.size(), 4u);
  EXPECT_EQ(seen.front(), Stage::kCenterline);
  EXPECT_EQ(seen[1], Stage::kBaseline);
  EXPECT_EQ(seen[2], Stage::kOptimize);
  EXPECT_EQ(seen.back(), Stage::kCheck);
}

TEST(Planner, ReportsEveryHalfStepsOutcomeInThePlanAndItsProgress) {
  const core::Scenario s = scenario("open-3");
  int last_half_steps = 0, last_converged = 0;
  PlanRequestOptions o;
  o.on_progress = [&](const Progress& p) {
    EXPECT_GE(p.half_steps, last_half_steps);  // counts only grow within one net length
    EXPECT_LE(p.converged, p.half_steps);
    last_half_steps = p.half_steps;
    last_converged = p.converged;
  };
  const core::Plan p = plan(s, o);
  ASSERT_EQ(p.status, core::PlanStatus::kOk) << p.message;
  const auto& steps = p.optimizer.half_steps;
  ASSERT_EQ(static_cast<int>(steps.size()), s.planner.iterations);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].robot, i % 2 == 0 ? "left" : "right") << i;  // Algorithm 1: left first
    EXPECT_GT(steps[i].iterations, 0) << i;
    EXPECT_FALSE(steps[i].status.empty()) << i;
    EXPECT_GE(steps[i].primal_infeasibility, 0.0) << i;
    EXPECT_EQ(steps[i].converged,
              steps[i].status == "solved" || steps[i].status == "solved to acceptable level")
        << i << ": " << steps[i].status;
  }
  // The last report (stage check) sums up the returned plan's half-steps.
  EXPECT_EQ(last_half_steps, s.planner.iterations);
  EXPECT_EQ(last_converged, p.optimizer.converged());
  EXPECT_EQ(half_step_progress({Stage::kCheck, 271, 0.0, 0.0, 1.45, 8, 6}),
            "half-steps 8, converged 6, iterations 271");
}

TEST(Planner, CancellationReturnsErrorCancelled) {
  std::atomic<int> iterations{0};
  PlanRequestOptions o;
  o.on_progress = [&](const Progress& p) {
    if (p.stage == Stage::kOptimize) ++iterations;
  };
  o.is_cancelled = [&] { return iterations.load() >= 3; };
  const core::Plan p = plan(scenario("open-3"), o);
  EXPECT_EQ(p.status, core::PlanStatus::kError);
  EXPECT_EQ(p.message, "cancelled");
  EXPECT_LT(iterations.load(), 10);
}

TEST(Planner, TimeLimitReturnsErrorNamingTheStage) {
  PlanRequestOptions o;
  o.limits.max_planning_time_s = 1e-4;
  const core::Plan p = plan(scenario("open-3"), o);
  EXPECT_EQ(p.status, core::PlanStatus::kError);
  EXPECT_NE(p.message.find("time limit"), std::string::npos) << p.message;
}

TEST(Planner, PointLimitAndBadLimitsAreErrors) {
  PlanRequestOptions o;
  o.limits.max_N = 50;
  core::Scenario s = scenario("open-3");
  s.planner.N.reset();  // auto needs ~110
  const core::Plan p = plan(s, o);
  EXPECT_EQ(p.status, core::PlanStatus::kError);
  EXPECT_NE(p.message.find("limit of 50"), std::string::npos) << p.message;
  o.limits.max_N = 1;
  EXPECT_NE(plan(s, o).message.find("max_N"), std::string::npos);
}

TEST(Planner, UnreachableGoalIsAnErrorFromTheCenterline) {
  core::Scenario s = scenario("open-3");
  s.grid.paint_box(core::Vec2(4.0, 1.5), core::Vec2(0.2, 3.0));  // a wall before the goal
  const core::Plan p = plan(s);
  EXPECT_EQ(p.status, core::PlanStatus::kError);
  EXPECT_EQ(p.message.rfind("centerline:", 0), 0u) << p.message;
}

TEST(Planner, EveryErrorPlanSaysWhyTyped) {
  const core::Scenario open3 = scenario("open-3");
  EXPECT_EQ(Planner().run(open3).failure, PlanFailure::kNone);

  core::Scenario walled = open3;
  walled.grid.paint_box(core::Vec2(4.0, 1.5), core::Vec2(0.2, 3.0));
  EXPECT_EQ(Planner().run(walled).failure, PlanFailure::kNoPath);

  PlanRequestOptions few;
  few.limits.max_N = 50;
  core::Scenario automatic = open3;
  automatic.planner.N.reset();
  const PlanOutcome too_many = Planner(few).run(automatic);
  EXPECT_EQ(too_many.failure, PlanFailure::kTooManyPoints);
  EXPECT_EQ(too_many.plan.message.rfind("baseline: the path needs N = ", 0), 0u)
      << too_many.plan.message;

  PlanRequestOptions bad;
  bad.limits.max_N = 1;
  EXPECT_EQ(Planner(bad).run(open3).failure, PlanFailure::kBadLimits);

  PlanRequestOptions quick;
  quick.limits.max_planning_time_s = 1e-4;
  EXPECT_EQ(Planner(quick).run(open3).failure, PlanFailure::kTimeLimit);

  PlanRequestOptions cancelled;
  cancelled.is_cancelled = [] { return true; };
  const PlanOutcome c = Planner(cancelled).run(open3);
  EXPECT_EQ(c.failure, PlanFailure::kCancelled);
  EXPECT_EQ(c.plan.status, core::PlanStatus::kError);
  EXPECT_STREQ(to_string(PlanFailure::kTooManyPoints), "too_many_points");
}

TEST(AutoPointCount, LeavesRoomInEveryStep) {
  const core::Scenario s = scenario("open-3");
  const int n = auto_point_count(s, 4.0, 4.2, 1.0);
  EXPECT_GE((n - 1) * 0.85 * s.planner.step_length_max, 4.2);
  EXPECT_GE((n - 1) * 0.85 * s.planner.step_turn_max, 1.0);
  EXPECT_LE((n - 2) * 0.85 * s.planner.step_length_max, 4.2 + 0.05);
}

}  // namespace
}  // namespace duo::planner
