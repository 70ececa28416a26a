// The plan JSON of plan.md: round trip, and refusal of malformed files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string_view>
#include <utility>

#include "duo/core/plan_json.hpp"

namespace duo::core {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

Plan sample_plan() {
  Plan p;
  p.scenario = "lab-8";
  p.status = PlanStatus::kInfeasible;
  p.message = "best attempt";
  p.net_length = 1.45;
  p.d_min = 0.42;
  p.d_rest = 0.923;
  p.step_time = 0.2;
  for (int i = 0; i < 3; ++i) {
    p.left.push_back({0.2 * i, 0.5 + 0.05 * i, 2.05, 0.1 * i});
    p.right.push_back({0.2 * i, 0.5 + 0.05 * i, 1.45, -0.1 * i});
  }
  p.cost = {10.5, 1.25, 3.0, 0.125, 6.125};
  p.net_search = {{1.2, 20.0, 4.0, true}, {1.45, 10.5, 3.0, false}};
  p.timing = {1.5, 0.25, 0.5, 0.75};
  p.optimizer.half_steps = {{"left", "solved", true, 37, 1e-9, 4e-4, true},
                            {"right", "maximum iterations exceeded", false, 60, 0.0, 3.5, false}};
  p.feasible = false;
  p.violations = {{FeasibilityCheck::kSeparation, std::nullopt, 2, "too far"},
                  {FeasibilityCheck::kHeading, std::string("left"), 1, "off"}};
  return p;
}

json sample_json() { return json::parse(plan_to_json(sample_plan())); }

std::string refusal(const json& j) {
  try {
    plan_from_json(j.dump(), "p.json");
  } catch (const PlanFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("error: p.json: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

TEST(PlanJson, RoundTripsEveryField) {
  const Plan p = sample_plan();
  EXPECT_EQ(plan_from_json(plan_to_json(p), "p.json"), p);
}

TEST(PlanJson, WritesTheKeysOfPlanMd) {
  const json j = sample_json();
  for (const char* key :
       {"scenario", "status", "message", "net_length", "d_min", "d_rest", "step_time", "left",
        "right", "cost", "net_search", "timing_s", "checks"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_EQ(j["left"][1], json({0.2, 0.55, 2.05, 0.1}));
  EXPECT_EQ(j["checks"]["violations"][0]["check"], 3);
  EXPECT_EQ(j["checks"]["violations"][0]["name"], "separation");
  EXPECT_EQ(j["checks"]["violations"][1]["check"], 8);
  EXPECT_EQ(j["checks"]["violations"][1]["name"], "heading");
  EXPECT_FALSE(j["checks"]["violations"][0].contains("robot"));
  EXPECT_EQ(j["checks"]["violations"][1]["robot"], "left");
  EXPECT_EQ(j["cost"]["expansion"], 6.125);
}

TEST(PlanJson, WritesTheOptimizersReportWithItsCounts) {
  const json j = sample_json();
  EXPECT_EQ(j["optimizer"]["half_steps"], 2);
  EXPECT_EQ(j["optimizer"]["converged"], 1);
  EXPECT_EQ(j["optimizer"]["iterations"], 97);
  EXPECT_EQ(j["optimizer"]["steps"][1]["status"], "maximum iterations exceeded");
  EXPECT_EQ(j["optimizer"]["steps"][1]["accepted"], false);
  EXPECT_EQ(j["optimizer"]["steps"][0]["primal_infeasibility"], 1e-9);
  // A plan without a report (an error plan, or a file of plan.md's keys only) has no key.
  Plan bare = sample_plan();
  bare.optimizer = {};
  EXPECT_FALSE(json::parse(plan_to_json(bare)).contains("optimizer"));
  EXPECT_EQ(plan_from_json(plan_to_json(bare), "p.json"), bare);
}

TEST(PlanJson, RefusesAnOptimizerReportThatDoesNotAddUp) {
  json j = sample_json();
  j["optimizer"]["converged"] = 2;
  EXPECT_THAT(refusal(j), HasSubstr("optimizer.converged: is 2 but its steps add up to 1"));
  j = sample_json();
  j["optimizer"]["iterations"] = 96;
  EXPECT_THAT(refusal(j), HasSubstr("optimizer.iterations: is 96 but its steps add up to 97"));
  j = sample_json();
  j["optimizer"]["steps"][0]["robot"] = "middle";
  EXPECT_THAT(refusal(j), HasSubstr("optimizer.steps[0].robot: expected left or right"));
  j = sample_json();
  j["optimizer"]["steps"][0]["iterations"] = -1;
  EXPECT_THAT(refusal(j), HasSubstr("optimizer.steps[0].iterations: expected a whole number"));
  j = sample_json();
  j["optimizer"]["steps"][0].erase("accepted");
  EXPECT_THAT(refusal(j), HasSubstr("optimizer.steps[0].accepted: is required"));
}

TEST(PlanJson, StatusMapsOntoExitCodes) {
  EXPECT_EQ(exit_code(PlanStatus::kOk), 0);
  EXPECT_EQ(exit_code(PlanStatus::kInfeasible), 1);
  EXPECT_EQ(exit_code(PlanStatus::kError), 2);
  EXPECT_STREQ(to_string(PlanStatus::kOk), "ok");
}

TEST(PlanJson, RefusesMissingAndUnknownKeys) {
  json j = sample_json();
  j.erase("d_rest");
  EXPECT_THAT(refusal(j), HasSubstr("p.json: d_rest: is required"));
  j = sample_json();
  j["cost"].erase("obs");
  EXPECT_THAT(refusal(j), HasSubstr("p.json: cost.obs: is required"));
  j = sample_json();
  j["extra"] = 1;
  EXPECT_THAT(refusal(j), HasSubstr("p.json: extra: unknown key"));
}

TEST(PlanJson, RefusesWrongLengths) {
  json j = sample_json();
  j["left"][1] = json({0.2, 0.55, 2.05});
  EXPECT_THAT(refusal(j), HasSubstr("left[1]: expected [t, x, y, phi], got [0.2,0.55,2.05]"));
  j = sample_json();
  j["right"].erase(2);
  EXPECT_THAT(refusal(j), HasSubstr("right: has 2 points, left has 3: they must be equal"));
  j = sample_json();
  j["left"] = json::array();
  j["right"] = json::array();
  EXPECT_THAT(refusal(j), HasSubstr("left: has no points"));
  j["status"] = "error";
  EXPECT_EQ(refusal(j), "") << "an error plan carries no trajectories";
}

TEST(PlanJson, RefusesNanAndWrongTypes) {
  // JSON has no NaN: a writer that emits one produces a file that is not JSON, or null.
  std::string text = plan_to_json(sample_plan());
  text.replace(text.find("1.45"), 4, "NaN");
  EXPECT_THROW(plan_from_json(text, "p.json"), PlanFileError);
  json j = sample_json();
  j["left"][0][1] = nullptr;
  EXPECT_THAT(refusal(j), HasSubstr("left[0]: expected a number, got null"));
  j = sample_json();
  j["net_length"] = "long";
  EXPECT_THAT(refusal(j), HasSubstr("net_length: expected a number"));
  j = sample_json();
  j["status"] = "maybe";
  EXPECT_THAT(refusal(j), HasSubstr("status: expected ok, infeasible or error"));
  j = sample_json();
  j["checks"]["violations"][0]["check"] = 9;
  EXPECT_THAT(refusal(j), HasSubstr("checks.violations[0].check: expected a check number 1..8"));
  j = sample_json();
  j["checks"]["violations"][0]["name"] = "heading";  // check 3 is separation
  EXPECT_THAT(refusal(j), HasSubstr("checks.violations[0].name: expected 'separation' for check 3, "
                                    "got 'heading'"));
  EXPECT_THAT(
      [] {
        try {
          plan_from_json("{\"scenario\": ", "p.json");
        } catch (const PlanFileError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("p.json: not valid JSON"));
  // Found by fuzz_plan: a number too large for a double is not a crash but a refusal.
  std::string huge = plan_to_json(sample_plan());
  huge.replace(huge.find("1.45"), 4, "1e400");
  EXPECT_THROW(plan_from_json(huge, "p.json"), PlanFileError);
}

TEST(PlanJson, RefusesTimesAndHeadingsOffTheFormat) {
  json j = sample_json();
  j["left"][2][0] = 0.5;
  EXPECT_THAT(refusal(j), HasSubstr("left[2]: t must be 0.4 (index * step_time), got 0.5"));
  j = sample_json();
  j["right"][1][3] = 4.0;
  EXPECT_THAT(refusal(j), HasSubstr("right[1]: phi must lie in (-pi, pi], got 4"));
  j = sample_json();
  j["step_time"] = 0;
  EXPECT_THAT(refusal(j), HasSubstr("step_time: must be positive"));
}

TEST(PlanJson, WritingANonFiniteValueFailsLoudly) {
  Plan p = sample_plan();
  p.cost.total = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plan_to_json(p), PlanFileError);
}

TEST(PlanJson, SavesAndLoadsFiles) {
  const auto file = std::filesystem::temp_directory_path() / "duo_core_plan_test.json";
  save_plan(sample_plan(), file);
  EXPECT_EQ(load_plan(file), sample_plan());
  std::filesystem::remove(file);
  try {
    load_plan(file);
    FAIL();
  } catch (const PlanFileError& e) {
    EXPECT_EQ(std::string(e.what()), "error: " + file.string() + ": no such file");
  }
  EXPECT_THROW(save_plan(sample_plan(), "/nonexistent/dir/plan.json"), PlanFileError);
}

// The strings of plan.md's enumerations, both ways, for every value.
TEST(PlanNames, EveryStatusRoundTripsThroughItsString) {
  const std::pair<PlanStatus, std::string_view> expected[] = {
      {PlanStatus::kOk, "ok"},
      {PlanStatus::kInfeasible, "infeasible"},
      {PlanStatus::kError, "error"}};
  for (const auto& [status, name] : expected) {
    EXPECT_EQ(to_string(status), name);
    EXPECT_EQ(parse_plan_status(name), status) << name;
  }
  for (const char* text : {"", "OK", "ok ", "feasible", "failed"}) {
    EXPECT_FALSE(parse_plan_status(text)) << "'" << text << "'";
  }
}

TEST(PlanNames, EveryCheckRoundTripsThroughItsNameAndNumber) {
  // plan.md "What makes a plan feasible", numbered and named as there.
  const std::pair<FeasibilityCheck, std::string_view> expected[] = {
      {FeasibilityCheck::kEnds, "ends"},
      {FeasibilityCheck::kSteps, "steps"},
      {FeasibilityCheck::kSeparation, "separation"},
      {FeasibilityCheck::kClearance, "clearance"},
      {FeasibilityCheck::kObjects, "objects"},
      {FeasibilityCheck::kGathering, "gathering"},
      {FeasibilityCheck::kEnclosure, "enclosure"},
      {FeasibilityCheck::kHeading, "heading"}};
  int number = 1;
  for (const auto& [check, name] : expected) {
    EXPECT_EQ(to_string(check), name);
    EXPECT_EQ(check_number(check), number);
    EXPECT_EQ(parse_feasibility_check(name), check) << name;
    EXPECT_EQ(feasibility_check_from_number(number), check) << number;
    ++number;
  }
  for (const char* text : {"", "Ends", "object", "clearance ", "3"}) {
    EXPECT_FALSE(parse_feasibility_check(text)) << "'" << text << "'";
  }
  for (int n : {-1, 0, 9, 100}) EXPECT_FALSE(feasibility_check_from_number(n)) << n;
}

}  // namespace
}  // namespace duo::core
