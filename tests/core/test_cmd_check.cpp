// `duo check` and `duo plot` as the operator runs them: exit codes 0/1/2, one line on stderr.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "duo/core/plan_json.hpp"
#include "duo/core/scenario.hpp"
#include "duo/test/process.hpp"

namespace duo::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path kOpen3 = fs::path(DUO_SOURCE_DIR) / "scenarios/open-3.yaml";

// A straight drive of open-3 from start to goal, 0.05 m a step, 0.6 m apart.
Plan open3_plan() {
  Plan p;
  p.scenario = "open-3";
  p.status = PlanStatus::kOk;
  p.net_length = 1.45;
  p.step_time = 0.2;
  const Scenario s = load_scenario(kOpen3);
  const int n = 77;
  for (int i = 0; i < n; ++i) {
    const double x = 0.6 + 0.05 * i;
    p.left.push_back({0.2 * i, x, s.start_left.y, 0.0});
    p.right.push_back({0.2 * i, x, s.start_right.y, 0.0});
  }
  return p;
}

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("duo_cli_" + name); }

test::RunResult duo(std::vector<std::string> args) {
  args.insert(args.begin(), test::bin("duo"));
  return test::run(args, 30s);
}

TEST(DuoCheck, ExitsOneAndPrintsEachViolation) {
  // The straight drive runs over objects[1] with the left robot and objects[2] with the right.
  const fs::path plan = temp("straight.json");
  save_plan(open3_plan(), plan);
  const auto r = duo({"check", kOpen3.string(), plan.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("check 5 (objects) left [38]: point 38 is 0.1000 m from the centre "
                               "of objects[1]"));
  EXPECT_THAT(r.out, HasSubstr("check 5 (objects) right [56]"));
  EXPECT_THAT(r.out, HasSubstr("infeasible: 14 violations"));
  fs::remove(plan);
}

TEST(DuoCheck, ExitsZeroOnAFeasiblePlan) {
  // The feasible plan of the feasibility tests, on its own small scenario.
  const fs::path scenario = temp("small.yaml");
  {
    std::ofstream out(scenario);
    out << "name: small\nmap: {resolution: 0.05, size: [4.0, 3.0]}\n"
           "objects: [{position: [2.0, 1.7]}]\n"
           "start: {left: [0.5, 2.0, 0.0], right: [0.5, 1.4, 0.0]}\n"
           "goal: {left: [3.5, 2.0, 0.0], right: [3.5, 1.4, 0.0]}\nnet: {length: 1.0}\n";
  }
  Plan p;
  p.scenario = "small";
  p.status = PlanStatus::kOk;
  p.net_length = 1.0;
  p.feasible = true;
  for (int i = 0; i < 61; ++i) {
    p.left.push_back({0.2 * i, 0.5 + 0.05 * i, 2.0, 0.0});
    p.right.push_back({0.2 * i, 0.5 + 0.05 * i, 1.4, 0.0});
  }
  const fs::path plan = temp("small.json");
  save_plan(p, plan);
  const auto r = duo({"check", scenario.string(), plan.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("feasible: 0 violations in 61 points per robot"));
  fs::remove(plan);
  fs::remove(scenario);
}

TEST(DuoCheck, ExitsTwoWithOneLineOnABadScenario) {
  const fs::path bad = fs::path(DUO_SHARED_DIR) / "scenarios/bad/misspelt-key.yaml";
  const auto r = duo({"check", bad.string(), "/nonexistent.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + bad.string() +
                       ": robot.radious: unknown key (did you mean "
                       "'radius'?)\n");
}

TEST(DuoCheck, ExitsTwoWithOneLineOnABadPlan) {
  const fs::path plan = temp("bad.json");
  {
    std::ofstream out(plan);
    out << "{\"scenario\": \"open-3\"}";
  }
  const auto r = duo({"check", kOpen3.string(), plan.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + plan.string() + ": status: is required\n");
  fs::remove(plan);
  const auto missing = duo({"check", kOpen3.string(), "/nonexistent/plan.json"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "error: /nonexistent/plan.json: no such file\n");
}

TEST(DuoCheck, ExitsTwoOnMissingArguments) {
  const auto r = duo({"check", kOpen3.string()});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(DuoPlot, WritesThePictureAndRefusesUnknownFormats) {
  const fs::path plan = temp("plot.json");
  save_plan(open3_plan(), plan);
  const fs::path png = temp("plot.png");
  auto r = duo({"plot", kOpen3.string(), plan.string(), png.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(png), 1000u);
  r = duo({"plot", kOpen3.string(), plan.string(), temp("plot.gif").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("use .svg or .png"));
  fs::remove(plan);
  fs::remove(png);
}

}  // namespace
}  // namespace duo::core
