// report.json carries cli.md's fields with their names, types and nesting, in cli.md's order;
// what no simulator told is null.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "duo/mission/report.hpp"

namespace duo::mission {
namespace {

TEST(MissionReportTest, HasEveryFieldOfCliMdInItsOrder) {
  MissionReport r;
  r.scenario = "lab-8";
  r.controller = "mrac";
  r.success = true;
  r.net_length = 1.45;
  r.duration_s = 41.2;
  r.objects = ObjectCount{8, 7};
  r.collisions = Collisions{0, 2};
  r.left = {0.012, 0.031};
  r.right = {0.011, 0.029};
  r.plan_status = core::PlanStatus::kOk;
  r.plan_N = 200;
  r.plan_cost_total = 12.5;
  r.planning_s = 3.25;
  r.processes = {{"bridge-left", 0, 21.5}, {"sim", 137, 80.0}};
  const auto j = nlohmann::ordered_json::parse(report_to_json(r));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  const std::vector<std::string> expected = {"scenario",   "controller", "success",    "net_length",
                                             "duration_s", "objects",    "collisions", "tracking",
                                             "plan",       "processes",  "plan_id",    "failures"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["scenario"], "lab-8");
  EXPECT_EQ(j["controller"], "mrac");
  EXPECT_EQ(j["success"], true);
  EXPECT_DOUBLE_EQ(j["net_length"].get<double>(), 1.45);
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 41.2);
  EXPECT_EQ(j["objects"]["total"], 8);
  EXPECT_EQ(j["objects"]["delivered"], 7);
  EXPECT_EQ(j["collisions"]["robot_robot"], 0);
  EXPECT_EQ(j["collisions"]["robot_obstacle"], 2);
  EXPECT_DOUBLE_EQ(j["tracking"]["left"]["rms_m"].get<double>(), 0.012);
  EXPECT_DOUBLE_EQ(j["tracking"]["right"]["max_m"].get<double>(), 0.029);
  EXPECT_EQ(j["plan"]["status"], "ok");
  EXPECT_EQ(j["plan"]["N"], 200);
  EXPECT_DOUBLE_EQ(j["plan"]["cost_total"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(j["plan"]["planning_s"].get<double>(), 3.25);
  ASSERT_EQ(j["processes"].size(), 2u);
  EXPECT_EQ(j["processes"][1]["name"], "sim");
  EXPECT_EQ(j["processes"][1]["exit"], 137);
  EXPECT_DOUBLE_EQ(j["processes"][0]["max_rss_mb"].get<double>(), 21.5);
  EXPECT_TRUE(j["failures"].empty());
}

TEST(MissionReportTest, DeliveredMeansWithinTheNetLengthOfTheGoalsMidpoint) {
  const core::Vec2 gl{2.0, 2.0}, gr{2.0, 1.0};  // midpoint (2, 1.5)
  const std::vector<core::Vec2> objects = {{2.0, 1.5}, {3.0, 1.5}, {3.01, 1.5}, {2.0, 0.0}};
  EXPECT_EQ(delivered_objects(objects, gl, gr, 1.0), 2);  // the centre and exactly 1.0 m
  EXPECT_EQ(delivered_objects(objects, gl, gr, 1.5), 4);
  EXPECT_EQ(delivered_objects({}, gl, gr, 1.0), 0);
}

TEST(MissionReportTest, ObjectsAndCollisionsAreNullWithoutASimulator) {
  MissionReport r;
  const auto j = nlohmann::json::parse(report_to_json(r));
  EXPECT_TRUE(j["objects"].is_null());
  EXPECT_TRUE(j["collisions"].is_null());
  EXPECT_TRUE(j["tracking"]["left"]["rms_m"].is_number());
  EXPECT_FALSE(j.contains("localisation"));  // only where a localiser ran beside a simulator
}

TEST(MissionReportTest, LocalisationAccuracyPerRobotWhenMeasured) {
  MissionReport r;
  r.localisation = std::pair{LocalisationAccuracy{0.012, 0.031, 0.004},
                             LocalisationAccuracy{0.011, 0.029, 0.005}};
  const auto j = nlohmann::json::parse(report_to_json(r));
  EXPECT_DOUBLE_EQ(j["localisation"]["left"]["rms_m"].get<double>(), 0.012);
  EXPECT_DOUBLE_EQ(j["localisation"]["left"]["max_m"].get<double>(), 0.031);
  EXPECT_DOUBLE_EQ(j["localisation"]["right"]["heading_rms_rad"].get<double>(), 0.005);
}

TEST(MissionReportTest, PlannedAndExecutedCostsWhenKnown) {
  MissionReport r;
  EXPECT_FALSE(nlohmann::json::parse(report_to_json(r)).contains("costs"));
  r.planned_cost = core::CostTerms{10.0, 1.0, 8.0, 0.0, 1.0};
  auto j = nlohmann::json::parse(report_to_json(r));
  EXPECT_DOUBLE_EQ(j["costs"]["planned"]["dist"].get<double>(), 8.0);
  EXPECT_TRUE(j["costs"]["executed"].is_null());  // the mission did not drive every point
  r.executed_cost = core::CostTerms{12.5, 1.5, 9.0, 0.5, 1.5};
  j = nlohmann::json::parse(report_to_json(r));
  EXPECT_DOUBLE_EQ(j["costs"]["executed"]["total"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(j["costs"]["executed"]["obs"].get<double>(), 0.5);
}

}  // namespace
}  // namespace duo::mission
