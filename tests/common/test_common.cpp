// The common library: domain resolution, logging, loops (config: test_config_fields.cpp).
#include <gtest/gtest.h>

#include <cstdlib>

#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/log.hpp"
#include "duo/common/rate_loop.hpp"

namespace {

TEST(Domain, FlagThenDuoThenRosThenZero) {
  ::setenv("DUO_ENVIRONMENT_FILE", "/nonexistent/duo-environment", 1);  // not this machine's
  ::unsetenv("DUO_DOMAIN_ID");
  ::unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(duo::app::resolve_domain(std::nullopt), 0);
  ::setenv("ROS_DOMAIN_ID", "7", 1);
  EXPECT_EQ(duo::app::resolve_domain(std::nullopt), 7);
  ::setenv("DUO_DOMAIN_ID", "12", 1);
  EXPECT_EQ(duo::app::resolve_domain(std::nullopt), 12);
  EXPECT_EQ(duo::app::resolve_domain(3), 3);
  ::setenv("DUO_DOMAIN_ID", "300", 1);
  EXPECT_THROW(duo::app::resolve_domain(std::nullopt), std::invalid_argument);
  ::unsetenv("DUO_DOMAIN_ID");
  ::unsetenv("ROS_DOMAIN_ID");
  ::unsetenv("DUO_ENVIRONMENT_FILE");
}

TEST(Logging, OneNamedLoggerPerComponentAndLevelsAreChecked) {
  EXPECT_EQ(duo::log::get("planner"), duo::log::get("planner"));
  EXPECT_EQ(duo::log::get("planner")->name(), "planner");
  EXPECT_NO_THROW(duo::log::set_level("warn"));
  EXPECT_EQ(duo::log::get("newcomer")->level(), spdlog::level::warn);
  EXPECT_THROW(duo::log::set_level("loud"), std::invalid_argument);
  duo::log::set_level("info");
}

TEST(PeriodRecorder, StatisticsOfKnownPeriods) {
  duo::common::PeriodRecorder rec(100);
  for (int i = 0; i < 99; ++i) rec.record(0.002);
  rec.record(0.010);
  rec.count_overrun();
  const auto s = rec.snapshot();
  EXPECT_EQ(s.cycles, 100u);
  EXPECT_EQ(s.overruns, 1u);
  EXPECT_NEAR(s.period_mean, (99 * 0.002 + 0.010) / 100, 1e-12);
  EXPECT_DOUBLE_EQ(s.period_p50, 0.002);
  EXPECT_DOUBLE_EQ(s.period_max, 0.010);
  EXPECT_NEAR(s.rate_hz, 1.0 / s.period_mean, 1e-9);
}

TEST(PeriodRecorder, WindowKeepsOnlyRecentPeriods) {
  duo::common::PeriodRecorder rec(10);
  for (int i = 0; i < 10; ++i) rec.record(1.0);
  for (int i = 0; i < 10; ++i) rec.record(0.01);
  EXPECT_DOUBLE_EQ(rec.snapshot().period_max, 0.01);
  EXPECT_EQ(rec.snapshot().cycles, 20u);
}

TEST(RateLoop, RunsUntilTheStepSaysStopAndCountsCycles) {
  duo::common::RateLoop loop(std::chrono::milliseconds(1));
  int n = 0;
  loop.run([&](auto) { return ++n < 50; });
  EXPECT_EQ(n, 50);
  EXPECT_EQ(loop.stats().cycles, 49u);  // periods between 50 starts
  EXPECT_GT(loop.stats().period_mean, 0.0);
}

TEST(RateLoop, StopFromAnotherThreadEndsTheLoop) {
  duo::common::RateLoop loop(std::chrono::milliseconds(1));
  std::thread t([&] { loop.run([](auto) { return true; }); });
  loop.stop();
  t.join();
  EXPECT_TRUE(loop.stopping());
}

}  // namespace
