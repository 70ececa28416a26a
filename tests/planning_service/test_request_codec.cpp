// The PlanTask request carries the whole scenario; the server refuses bad ones by field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "duo/planner_service/request_codec.hpp"

namespace {

using duo::planner_service::BadRequest;
using duo::planner_service::decode_request;
using duo::planner_service::encode_request;
using duo::planner_service::RequestLimits;

duo::core::Scenario lab8() {
  return duo::core::load_scenario(std::string(DUO_SOURCE_DIR) + "/scenarios/lab-8.yaml");
}

void expect_refused(const duo_msgs::srv::PlanTask_Request& r, const std::string& field,
                    const RequestLimits& limits = {}) {
  try {
    decode_request(r, limits);
    FAIL() << "accepted a request with a bad " << field;
  } catch (const BadRequest& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(RequestCodec, RoundTripGivesTheSameScenario) {
  for (const char* name : {"lab-8", "mapped-5", "corridor-6", "open-3", "paper-sim"}) {
    const auto s =
        duo::core::load_scenario(std::string(DUO_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const auto d = decode_request(encode_request(s, "id-1"), {});
    EXPECT_EQ(d.name, s.name);
    EXPECT_EQ(d.grid.width(), s.grid.width());
    EXPECT_EQ(d.grid.height(), s.grid.height());
    EXPECT_EQ(d.grid.resolution(), s.grid.resolution()) << "resolution must travel exactly";
    EXPECT_EQ(d.grid.origin(), s.grid.origin());
    EXPECT_EQ(d.grid.cells(), s.grid.cells()) << name;
    ASSERT_EQ(d.circles.size(), s.circles.size());
    for (std::size_t i = 0; i < s.circles.size(); ++i) {
      EXPECT_EQ(d.circles[i].center, s.circles[i].center);
      EXPECT_EQ(d.circles[i].radius, s.circles[i].radius);
    }
    EXPECT_EQ(d.start_left, s.start_left);
    EXPECT_EQ(d.goal_right, s.goal_right);
    EXPECT_EQ(d.net.length, s.net.length);
    EXPECT_EQ(d.net.search_min, s.net.search_min);
    EXPECT_EQ(d.net.search_max, s.net.search_max);
    EXPECT_EQ(d.planner.N, s.planner.N);
    EXPECT_EQ(d.planner.expansion, s.planner.expansion);
    EXPECT_EQ(d.planner.weights.kd2, s.planner.weights.kd2);
    EXPECT_EQ(d.robot_radius, s.robot_radius);
  }
}

TEST(RequestCodec, GridSizeMismatchIsRefused) {
  auto r = encode_request(lab8(), "x");
  r.grid().data().pop_back();
  expect_refused(r, "grid.data");
}

TEST(RequestCodec, BillionCellGridIsRefusedBeforeAnythingIsAllocated) {
  auto r = encode_request(lab8(), "x");
  r.grid().info().width(40000);
  r.grid().info().height(25000);
  expect_refused(r, "exceeds the service's limit");
}

TEST(RequestCodec, NonFiniteNumbersAreRefusedByField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto a = encode_request(lab8(), "x");
  a.objects()[2].y(nan);
  expect_refused(a, "objects[2].y");
  auto b = encode_request(lab8(), "x");
  b.start_left().phi(std::numeric_limits<double>::infinity());
  expect_refused(b, "start_left.phi");
  auto c = encode_request(lab8(), "x");
  c.weights()[5] = nan;  // kd1, refused by the field list a scenario's planner: follows
  expect_refused(c, "error: request x: planner.weights.kd1: must be a finite number");
  auto d = encode_request(lab8(), "x");
  d.grid_resolution(nan);
  expect_refused(d, "grid_resolution");
}

TEST(RequestCodec, HugeNAndIterationsAreRefused) {
  auto a = encode_request(lab8(), "x");
  a.n_points(10'000'000);
  expect_refused(a, "n_points");
  auto b = encode_request(lab8(), "x");
  b.iterations(1'000'000);
  expect_refused(b, "iterations");
  auto c = encode_request(lab8(), "x");
  c.weights().resize(3);
  expect_refused(c, "weights");
  auto d = encode_request(lab8(), "x");
  d.expansion("wobbly");
  expect_refused(d, "expansion");
}

TEST(RequestCodec, PlannerNetAndRobotFollowTheScenarioFileFieldLists) {
  auto a = encode_request(lab8(), "x");
  a.n_points(1);
  expect_refused(a, "error: request x: planner.N: must be in [2, 10000], got 1");
  auto b = encode_request(lab8(), "x");
  b.step_time(0);
  expect_refused(b, "error: request x: planner.step_time: must be in (0, 10] s, got 0");
  auto c = encode_request(lab8(), "x");
  c.weights()[13] = -1;
  expect_refused(c, "error: request x: planner.weights.a4: must be >= 0, got -1");
  auto d = encode_request(lab8(), "x");
  d.net_search_min(3.5);
  d.net_search_max(1.0);
  expect_refused(d, "error: request x: net.search: must be increasing, got [3.5, 1]");
  auto e = encode_request(lab8(), "x");
  e.robot_radius(-0.2);
  expect_refused(e, "error: request x: robot.radius: must be > 0 m, got -0.2");
}

TEST(RequestCodec, ScenarioRulesApplyToRequestsToo) {
  auto r = encode_request(lab8(), "x");
  r.goal_left().x(50.0);  // outside the map
  expect_refused(r, "goal");
  auto n = encode_request(lab8(), "x");
  n.net_auto(false);
  n.net_length(0.3);  // shorter than two robot radii
  expect_refused(n, "net");
}

}  // namespace
