// Stage 1: the visit order (exact and 2-opt), the legs around obstacles, the resampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/centerline.hpp"

namespace duo::planner {
namespace {

std::vector<std::vector<double>> euclidean(const std::vector<core::Vec2>& pts) {
  std::vector<std::vector<double>> c(pts.size(), std::vector<double>(pts.size()));
  for (std::size_t a = 0; a < pts.size(); ++a)
    for (std::size_t b = 0; b < pts.size(); ++b) c[a][b] = (pts[a] - pts[b]).norm();
  return c;
}

double brute_force_best(const std::vector<std::vector<double>>& cost) {
  std::vector<int> order(cost.size() - 2);
  std::iota(order.begin(), order.end(), 1);
  double best = 1e300;
  do best = std::min(best, tour_cost(cost, order));
  while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(VisitOrder, ExactOrderMatchesBruteForce) {
  std::mt19937 rng{3};
  std::uniform_real_distribution<double> u(0, 5);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<core::Vec2> pts;
    for (int k = 0; k < 8; ++k) pts.emplace_back(u(rng), u(rng));
    const auto cost = euclidean(pts);
    const std::vector<int> order = order_visits(cost, 12);
    ASSERT_EQ(order.size(), 6u);
    EXPECT_NEAR(tour_cost(cost, order), brute_force_best(cost), 1e-9);
  }
}

TEST(VisitOrder, TwoOptIsAValidPermutationAndNearTheOptimum) {
  std::mt19937 rng{5};
  std::uniform_real_distribution<double> u(0, 5);
  std::vector<core::Vec2> pts;
  for (int k = 0; k < 10; ++k) pts.emplace_back(u(rng), u(rng));
  const auto cost = euclidean(pts);
  std::vector<int> order = order_visits(cost, 0);  // force the heuristic
  const double heuristic = tour_cost(cost, order);
  std::sort(order.begin(), order.end());
  for (int k = 0; k < 8; ++k) EXPECT_EQ(order[k], k + 1);
  EXPECT_LE(heuristic, 1.15 * brute_force_best(cost));
}

TEST(VisitOrder, RefusesAMalformedMatrix) {
  EXPECT_THROW(order_visits({{0.0}}, 12), std::invalid_argument);
  EXPECT_THROW(order_visits({{0.0, 1.0}, {1.0}}, 12), std::invalid_argument);
}

TEST(Resample, EquallySpacedWithTangentHeadingsAndFixedEnds) {
  const std::vector<core::Vec2> line = {{0, 0}, {1, 0}, {1, 1}};
  const auto poses = resample(line, 21, 0.3, 1.2);
  ASSERT_EQ(poses.size(), 21u);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    EXPECT_NEAR((poses[i].position() - poses[i - 1].position()).norm(), 0.1, 0.03);
  }
  EXPECT_DOUBLE_EQ(poses.front().phi, 0.3);
  EXPECT_NEAR(poses.back().phi, 1.2, 1e-12);
  EXPECT_NEAR(poses[5].phi, 0.0, 1e-9);        // on the first segment
  EXPECT_NEAR(poses[15].phi, M_PI / 2, 1e-9);  // on the second
  EXPECT_THROW(resample(line, 1, 0, 0), std::invalid_argument);
}

TEST(Centerline, VisitsEveryCircleAndKeepsClearOfObstacles) {
  const core::Scenario s =
      core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/paper-sim.yaml");
  const core::DistanceField field(s.grid);
  CenterlineOptions o;
  const Centerline c = build_centerline(s, field, o);
  std::vector<int> order = c.visit_order;
  std::sort(order.begin(), order.end());
  ASSERT_EQ(order.size(), s.circles.size());
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(order[k], static_cast<int>(k));
  // Passes through every centre (no slack), within a corner cut.
  for (const core::Circle& circle : s.circles) {
    double nearest = 1e9;
    for (std::size_t k = 1; k < c.polyline.size(); ++k) {
      const core::Vec2 a = c.polyline[k - 1], b = c.polyline[k];
      const double t = std::clamp(
          (circle.center - a).dot(b - a) / std::max(1e-12, (b - a).squaredNorm()), 0.0, 1.0);
      nearest = std::min(nearest, (circle.center - (a + t * (b - a))).norm());
    }
    EXPECT_LT(nearest, o.corner_cut_max) << "circle at " << circle.center.transpose();
  }
  const auto poses = resample(c.polyline, 400, s.start_left.phi, s.goal_left.phi);
  for (const auto& p : poses) EXPECT_GE(field.distance(p.position()), o.clearance_min - 0.03);
  EXPECT_NEAR(
      (c.polyline.front() - 0.5 * (s.start_left.position() + s.start_right.position())).norm(), 0.0,
      1e-12);
  EXPECT_NEAR((c.polyline.back() - 0.5 * (s.goal_left.position() + s.goal_right.position())).norm(),
              0.0, 1e-12);
}

TEST(Centerline, IsDeterministic) {
  const core::Scenario s =
      core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/lab-8.yaml");
  const core::DistanceField field(s.grid);
  CenterlineOptions o;
  o.waypoint_slack = 0.3;
  const Centerline a = build_centerline(s, field, o), b = build_centerline(s, field, o);
  ASSERT_EQ(a.polyline.size(), b.polyline.size());
  for (std::size_t k = 0; k < a.polyline.size(); ++k) EXPECT_EQ(a.polyline[k], b.polyline[k]);
}

TEST(Centerline, ALegWithNoPathIsNamed) {
  core::Scenario s = core::load_scenario(std::string(DUO_SHARED_DIR) + "/scenarios/open-3.yaml");
  // Wall the goal off: a full-height bar at x = 4.0 (the scenario rules are not re-run).
  s.grid.paint_box(core::Vec2(4.0, 1.5), core::Vec2(0.2, 3.0));
  const core::DistanceField field(s.grid);
  try {
    build_centerline(s, field, CenterlineOptions{});
    FAIL() << "expected NoPathError";
  } catch (const NoPathError& e) {
    EXPECT_NE(std::string(e.what()).find("goal midpoint"), std::string::npos) << e.what();
  }
}

TEST(CenterlineOptions, ValidateNamesTheField) {
  CenterlineOptions o;
  o.clearance_min = -1;
  try {
    o.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clearance_min"), std::string::npos);
  }
}

}  // namespace
}  // namespace duo::planner
