// duo-localizer as a program: what it refuses before it opens anything.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "duo/test/process.hpp"

namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

const std::string kScenario = std::string(DUO_SHARED_DIR) + "/scenarios/lab-8.yaml";

duo::test::RunResult localizer(std::vector<std::string> args) {
  args.insert(args.begin(), duo::test::bin("duo-localizer"));
  return duo::test::run(args, 20s);
}

TEST(DuoLocalizer, NeedsAMap) {
  const auto r = localizer({"--robot", "left", "--port", "/dev/null"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--scenario or --map is required"));
}

TEST(DuoLocalizer, TakesTheScenarioOrAMapFileNotBoth) {
  const auto r = localizer({"--robot", "left", "--scenario", kScenario, "--map", "m.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("excludes"));
}

TEST(DuoLocalizer, RefusesABadStartPoseAndABadScenarioInOneLine) {
  auto r = localizer({"--robot", "left", "--scenario", kScenario, "--start", "1,2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--start: must be X,Y,PHI"));
  r = localizer({"--robot", "left", "--scenario",
                 std::string(DUO_SHARED_DIR) + "/scenarios/bad/misspelt-key.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("error: "));
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  r = localizer({"--robot", "middle", "--scenario", kScenario});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(DuoLocalizer, PrintsItsEffectiveConfigWithTheRobotsScanner) {
  const auto r = localizer({"--robot", "right", "--port", "/dev/lidar", "--print-config"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("robot: right"));
  EXPECT_THAT(r.out, HasSubstr("port: /dev/lidar"));
  EXPECT_THAT(r.out, HasSubstr("scanner:"));
}

}  // namespace
