// `duo plan` as a real child process: summary, --out, exit codes 0/2, quiet at warn.
#include <gtest/gtest.h>

#include <filesystem>

#include "duo/core/plan.hpp"
#include "duo/test/process.hpp"

namespace duo::planner {
namespace {

using namespace std::chrono_literals;

std::string scenario(const std::string& name) {
  return std::string(DUO_SHARED_DIR) + "/scenarios/" + name + ".yaml";
}

TEST(DuoPlan, PlansOpenThreeWritesThePlanAndExitsZero) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "duo-plan-test-open-3.json";
  std::filesystem::remove(out);
  const auto r = test::run(
      {test::bin("duo"), "plan", scenario("open-3"), "--out", out.string(), "--log-level", "warn"},
      120s);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("open-3: ok"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cost total"), std::string::npos);
  EXPECT_NE(r.out.find("centerline"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << "quiet at --log-level warn, got: " << r.err;
  const core::Plan p = core::load_plan(out);
  EXPECT_EQ(p.status, core::PlanStatus::kOk);
  EXPECT_EQ(p.scenario, "open-3");
  std::filesystem::remove(out);
}

TEST(DuoPlan, BadInputExitsTwoWithOneLine) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plan", scenario("open-3"), "--expansion", "wide"},
        std::vector<std::string>{"plan", scenario("open-3"), "--net-length", "long"},
        std::vector<std::string>{"plan", scenario("open-3"), "--net-length", "0.3"},
        std::vector<std::string>{"plan", scenario("open-3"), "--N", "2"},
        std::vector<std::string>{"plan", scenario("open-3"), "--plot", "x.txt"},
        std::vector<std::string>{
            "plan", std::string(DUO_SHARED_DIR) + "/scenarios/bad/misspelt-key.yaml"}}) {
    std::vector<std::string> argv = {test::bin("duo")};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = test::run(argv, 60s);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace duo::planner
