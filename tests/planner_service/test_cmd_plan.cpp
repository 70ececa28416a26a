// `duo plan` as a real child process: summary, --out, exit codes 0/2, quiet at warn.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "duo/core/plan_json.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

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

// Issue 13: each was accepted (or failed with a nonsense line) before.
TEST(DuoPlan, TimeoutsAndCountsPastTheirBoundsAreRefusedWithOneLine) {
  const std::string open3 = scenario("open-3");
  for (const auto& [args, line] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"plan", open3, "--remote", "--timeout", "1e308"},
            "error: duo: --timeout: must be in (0, 86400] s, got 1e+308\n"},
           {{"plan", open3, "--remote", "--timeout", "nan"},
            "error: duo: --timeout: must be a finite number, got nan\n"},
           {{"plan", open3, "--N", "100000000"},
            "error: duo: --N: must be in [5, 10000], got 100000000\n"},
           {{"plan", open3, "--N", "5000"},
            "error: open-3.yaml: planner.N: 5000 points, more than the 2000 duo plan plans in "
            "this process\n"},
           {{"service", "call", "/duo/plan", open3, "--timeout", "inf"},
            "error: duo: --timeout: must be a finite number, got inf\n"},
           {{"service", "list", "--wait", "-1"},
            "error: duo: --wait: must be in (0, 86400] s, got -1\n"}}) {
    std::vector<std::string> argv = {test::bin("duo")};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = test::run(argv, 30s);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_EQ(r.err, line);
  }
}

TEST(DuoPlan, TheNetLengthIsBoundedByTheMap) {
  const auto r =
      test::run({test::bin("duo"), "plan", scenario("open-3"), "--net-length", "1450"}, 30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("open-3.yaml: net.length: must be at most the map's diagonal ("),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("got 1450 m\n"), std::string::npos) << r.err;
}

// `duo --config FILE` reads FILE (it holds duo's common options) instead of ignoring it.
TEST(DuoPlan, TheConfigFileIsReadAndAGarbageOneIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("duo-plan-test-config-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto garbage = dir / "garbage.yaml";
  std::ofstream(garbage) << std::string(
      "\x7f"
      "ELF\x01\x02\x00\x00 [[[ \x1b[2J",
      17);
  auto r = test::run({test::bin("duo"), "--config", garbage.string(), "plan", scenario("open-3"),
                      "--net-length", "0.1"},
                     30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: " + garbage.string() + ": ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "raw bytes echoed: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  const auto typo = dir / "typo.yaml";
  std::ofstream(typo) << "domian: 3\n";
  r = test::run({test::bin("duo"), "plan", scenario("open-3"), "--config", typo.string()}, 30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + typo.string() + ": domian: unknown key (did you mean 'domain'?)\n");

  // What --print-config prints reads back, and the file's values are used.
  const auto good = dir / "duo.yaml";
  std::ofstream(good) << "domain: 42\nlog_level: warn\n";
  r = test::run({test::bin("duo"), "--config", good.string(), "--print-config"}, 30s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("domain: 42"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("log_level: warn"), std::string::npos) << r.out;
  r = test::run({test::bin("duo"), "--config", good.string(), "--domain", "7", "--log-level",
                 "info", "--print-config"},
                30s);
  EXPECT_NE(r.out.find("domain: 7"), std::string::npos) << "a flag wins: " << r.out;
  EXPECT_NE(r.out.find("log_level: info"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

// The same problem, the same words and exit code, whichever command reads the path.
TEST(DuoPlan, PathProblemsAreWordedAsEveryProgramWordsThem) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string expected = "error: " + dir.string() + ": is a directory, not a file\n";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plan", dir.string()},
        {"check", dir.string(), scenario("open-3")},
        {"plot", dir.string(), scenario("open-3"), "x.svg"}}) {
    std::vector<std::string> argv = {test::bin("duo")};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = test::run(argv, 30s);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_EQ(r.err, expected) << args[0];
  }
  const auto r = test::run({test::bin("duo-sim"), dir.string(), "--net-length", "1"}, 30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, expected);
  const auto missing = test::run({test::bin("duo"), "plan", "/nonexistent/x.yaml"}, 30s);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "error: /nonexistent/x.yaml: no such file\n");
}

// Waiting for a planning service that is not there: Ctrl-C ends the wait at once, not at the
// timeout (60 s).
TEST(DuoPlan, SigintEndsTheWaitForAPlanningService) {
  test::DomainLease domain;
  test::Process plan({test::bin("duo"), "plan", scenario("open-3"), "--remote", "--timeout", "600",
                      "--domain", std::to_string(domain.id())});
  ASSERT_TRUE(test::wait_until(
      [&] { return plan.err().find("waiting for the planning service") != std::string::npos; },
      30s))
      << plan.err();
  plan.signal(SIGINT);
  const auto code = plan.wait(20s);
  ASSERT_TRUE(code.has_value()) << "duo plan --remote did not answer SIGINT";
  EXPECT_EQ(*code, 2) << plan.err();  // an error plan: cancelled
  EXPECT_NE(plan.out().find("cancelled while waiting for the planning service"), std::string::npos)
      << plan.out();
}

}  // namespace
}  // namespace duo::planner
