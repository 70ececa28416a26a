// duo-planner's own config: its field list reads the shipped file, refuses with one line, and
// --print-config prints what it would run with.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "duo/planner_service/service_config.hpp"
#include "duo/test/process.hpp"

namespace {

using namespace std::chrono_literals;
using duo::planner_service::load_service_config;
using duo::planner_service::ServiceConfig;
using ::testing::HasSubstr;

const std::string kShipped = std::string(DUO_SOURCE_DIR) + "/deploy/config/duo-planner.yaml";

// A config file in the temporary folder, removed at the end of the test.
class ConfigFile {
 public:
  explicit ConfigFile(const std::string& text)
      : path_(testing::TempDir() + "duo-planner-" +
              testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml") {
    std::ofstream(path_) << text;
  }
  ~ConfigFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(ServiceConfig, TheShippedFileIsTheDefaults) {
  const ServiceConfig c = load_service_config(kShipped);
  const ServiceConfig d;
  EXPECT_EQ(c.pool.workers, d.pool.workers);
  EXPECT_EQ(c.pool.queue_limit, d.pool.queue_limit);
  EXPECT_EQ(c.progress_rate_hz, d.progress_rate_hz);
  EXPECT_EQ(c.limits.max_grid_cells, d.limits.max_grid_cells);
  EXPECT_EQ(c.limits.max_objects, d.limits.max_objects);
  EXPECT_EQ(c.limits.max_obstacles, d.limits.max_obstacles);
  EXPECT_EQ(c.limits.max_N, d.limits.max_N);
  EXPECT_EQ(c.limits.max_iterations, d.limits.max_iterations);
  EXPECT_EQ(c.limits.max_planning_time_s, d.limits.max_planning_time_s);
}

TEST(ServiceConfig, RefusesByKeyPath) {
  const auto refusal = [](const std::string& text) -> std::string {
    const ConfigFile f(text);
    try {
      load_service_config(f.path());
    } catch (const duo::config::ConfigError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_THAT(refusal("limits: {max_N: 1}\n"),
              HasSubstr(": limits.max_N: must be in [3, 10000], got 1"));
  EXPECT_THAT(refusal("workers: -1\n"), HasSubstr(": workers: must be in [0, 64], got -1"));
  EXPECT_THAT(refusal("progress_rate: 5\n"),
              HasSubstr(": progress_rate: unknown key (did you mean 'progress_rate_hz'?)"));
  EXPECT_THAT(refusal("limits: {max_grid_cells: 0}\n"),
              HasSubstr(": limits.max_grid_cells: must be in [1, 4e+06] cells, got 0"));
}

TEST(DuoPlannerProgram, PrintConfigPrintsWhatItReadsAndExitsZero) {
  const ConfigFile f("queue_limit: 3\nlimits: {max_N: 500}\n");
  const auto r =
      duo::test::run({duo::test::bin("duo-planner"), "--config", f.path(), "--print-config"}, 20s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("# duo-planner: effective configuration"));
  const auto back = duo::config::read_text<ServiceConfig>(r.out, "printed");
  EXPECT_EQ(back.pool.queue_limit, 3);
  EXPECT_EQ(back.limits.max_N, 500);
  EXPECT_EQ(back.limits.max_iterations, ServiceConfig{}.limits.max_iterations);
}

TEST(DuoPlannerProgram, ABadConfigIsOneLineAndExitTwo) {
  const ConfigFile f("limits: {max_iterations: 0}\n");
  const auto r = duo::test::run({duo::test::bin("duo-planner"), "--config", f.path()}, 20s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + f.path() + ": limits.max_iterations: must be in [1, 1000], got 0\n");
}

TEST(DuoProgram, PrintConfigPrintsTheCommonOptionsAndExitsZero) {
  const auto r = duo::test::run(
      {duo::test::bin("duo"), "--print-config", "--domain", "17", "--log-level", "warn"}, 20s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\ndomain: 17  #"));
  EXPECT_THAT(r.out, HasSubstr("\nlog_level: warn  #"));
  const auto none = duo::test::run({duo::test::bin("duo")}, 20s);
  EXPECT_EQ(none.exit_code, 2) << "a subcommand is still required without --print-config";
  EXPECT_THAT(none.err, HasSubstr("error: duo: a subcommand is required"));
}

}  // namespace

namespace {

// Issue 13: a service cannot be configured into holding what no scenario could ask for, nor
// into a million threads.
TEST(ServiceConfig, LimitsPastWhatAnyTaskNeedsAreRefused) {
  for (const auto& [yaml, line] : std::vector<std::pair<std::string, std::string>>{
           {"workers: 1000000\n", "workers: must be in [0, 64], got 1e+06"},
           {"queue_limit: 100000000\n", "queue_limit: must be in [0, 1000], got 1e+08"},
           {"progress_rate_hz: 1e9\n", "progress_rate_hz: must be in (0, 1000] Hz, got 1e+09"},
           {"limits: {max_N: 1000000}\n", "limits.max_N: must be in [3, 10000], got 1e+06"},
           {"limits: {max_grid_cells: 1000000000000}\n",
            "limits.max_grid_cells: must be in [1, 4e+06] cells, got 1e+12"},
           {"limits: {max_objects: 1000000}\n",
            "limits.max_objects: must be in [1, 1000], got 1e+06"},
           {"limits: {max_planning_time_s: 1e308}\n",
            "limits.max_planning_time_s: must be in (0, 3600] s, got 1e+308"}}) {
    const ConfigFile file(yaml);
    try {
      load_service_config(file.path());
      ADD_FAILURE() << yaml << " was accepted";
    } catch (const duo::config::ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), "error: " + file.path() + ": " + line);
    }
  }
}

}  // namespace
