// The summary of several runs: per controller, in the order the runs came, the counts, the
// tracking and the time each failed run ended at; its table and its JSON.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "demo/run_summary.hpp"

namespace duo::cli::demo {
namespace {

RunRecord run(const std::string& controller, int k, bool success, int delivered, double rms,
              double max, double duration) {
  RunRecord r;
  r.controller = controller;
  r.run = k;
  r.dir = controller + "-" + std::to_string(k);
  r.report.scenario = "open-3";
  r.report.controller = controller;
  r.report.success = success;
  r.report.net_length = 1.2;
  r.report.duration_s = duration;
  r.report.objects = duo::mission::ObjectCount{3, delivered};
  r.report.collisions = duo::mission::Collisions{0, success ? 0 : 1};
  r.report.left = {rms, max};
  r.report.right = {rms / 2, max / 2};
  r.report.plan_status = core::PlanStatus::kOk;
  if (!success) r.report.failures = {"controller-left stopped: tracking error", "second"};
  return r;
}

std::vector<RunRecord> compared() {
  return {run("mrac", 1, true, 3, 0.010, 0.030, 30.0), run("mrac", 2, true, 3, 0.020, 0.050, 30.0),
          run("model", 1, false, 0, 0.100, 0.200, 2.2),
          run("model", 2, false, 1, 0.080, 0.180, 3.4)};
}

TEST(RunSummaryTest, SummarisesEachControllerInTheOrderItsRunsCame) {
  const auto s = summarise(compared());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].controller, "mrac");
  EXPECT_EQ(s[0].runs, 2);
  EXPECT_EQ(s[0].succeeded, 2);
  EXPECT_EQ(s[0].delivered_min, 3);
  EXPECT_EQ(s[0].delivered_max, 3);
  EXPECT_EQ(s[0].objects_total, 3);
  EXPECT_NEAR(s[0].tracking_rms_m, 0.015, 1e-12);  // the worse robot's, the left, averaged
  EXPECT_NEAR(s[0].tracking_max_m, 0.050, 1e-12);
  EXPECT_TRUE(s[0].time_to_failure_s.empty());
  EXPECT_EQ(s[1].controller, "model");
  EXPECT_EQ(s[1].succeeded, 0);
  EXPECT_EQ(s[1].delivered_min, 0);
  EXPECT_EQ(s[1].delivered_max, 1);
  EXPECT_EQ(s[1].robot_obstacle, 2);
  EXPECT_EQ(s[1].time_to_failure_s, (std::vector<double>{2.2, 3.4}));
}

TEST(RunSummaryTest, TheTableHasARowPerControllerWithItsFigures) {
  const std::string t = summary_table(summarise(compared()));
  EXPECT_NE(t.find("time to failure"), std::string::npos) << t;
  EXPECT_NE(t.find("mrac"), std::string::npos) << t;
  EXPECT_NE(t.find("2/2"), std::string::npos) << t;
  EXPECT_NE(t.find("0-1/3"), std::string::npos) << t;
  EXPECT_NE(t.find("2.2-3.4 s"), std::string::npos) << t;
  EXPECT_NE(t.find("0.015 m"), std::string::npos) << t;
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 3) << t;  // the header and two rows
}

TEST(RunSummaryTest, TheJsonNamesEveryRunItsDirectoryAndFirstFailure) {
  const auto runs = compared();
  const auto j = nlohmann::json::parse(summary_to_json(runs, summarise(runs)));
  EXPECT_EQ(j["scenario"], "open-3");
  EXPECT_EQ(j["plan"]["status"], "ok");
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][2]["dir"], "model-1");
  EXPECT_EQ(j["runs"][2]["success"], false);
  EXPECT_EQ(j["runs"][2]["failure"], "controller-left stopped: tracking error");
  EXPECT_TRUE(j["runs"][0]["failure"].is_null());
  ASSERT_EQ(j["controllers"].size(), 2u);
  EXPECT_EQ(j["controllers"][1]["time_to_failure_s"], nlohmann::json::array({2.2, 3.4}));
  EXPECT_EQ(j["controllers"][1]["collisions"]["robot_obstacle"], 2);
}

TEST(RunSummaryTest, TheSpreadOfRunsIsTheirMeanAndLargestDistanceFromItPointForPoint) {
  const auto path = [](double dy, int points) {
    core::Trajectory t;
    for (int i = 0; i < points; ++i) t.push_back({0.2 * i, 0.1 * i, 1.0 + dy, 0.0});
    return t;
  };
  const RunSpread s = run_spread({path(0.0, 5), path(0.02, 5), path(-0.01, 4)});
  ASSERT_EQ(s.mean.size(), 4u);  // the shortest run sets how many points
  EXPECT_NEAR(s.mean[2].x(), 0.2, 1e-12);
  EXPECT_NEAR(s.mean[2].y(), 1.0 + 0.01 / 3, 1e-12);
  EXPECT_NEAR(s.radius[2], 0.02 - 0.01 / 3, 1e-12);  // the +2 cm run, from the mean
  EXPECT_TRUE(run_spread({}).mean.empty());
  EXPECT_EQ(run_spread({path(0.0, 3)}).radius, (std::vector<double>{0, 0, 0}));
}

TEST(RunSummaryTest, AFileThatCannotBeWrittenIsNamed) {
  try {
    save_summary({}, {}, "/no/such/dir/summary.json");
    FAIL() << "an unwritable summary was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/dir/summary.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace duo::cli::demo
