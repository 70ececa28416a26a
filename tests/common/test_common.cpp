// The DDS-free half of the services library: config, domain resolution, loops.
#include <gtest/gtest.h>

#include <cstdlib>

#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/log.hpp"
#include "duo/common/rate_loop.hpp"

namespace {

using duo::config::ConfigError;

TEST(Config, ReadsKnownKeysAndKeepsDefaults) {
  auto root = duo::config::load_section_text("rate: 250\nport: /dev/ttyUSB1\n", "bridge.yaml");
  double rate = 500;
  std::string port = "/dev/ttyUSB0";
  int baud = 1000000;
  root.read("rate", rate);
  root.read("port", port);
  root.read("baud", baud);
  root.finish();
  EXPECT_EQ(rate, 250);
  EXPECT_EQ(port, "/dev/ttyUSB1");
  EXPECT_EQ(baud, 1000000);
}

TEST(Config, UnknownKeyIsAnErrorNamingFileAndKeyPath) {
  auto root = duo::config::load_section_text("loop:\n  rate: 100\n  rat: 3\n", "ctl.yaml");
  auto loop = root.section("loop");
  double rate = 0;
  loop.read("rate", rate);
  try {
    loop.finish();
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "error: ctl.yaml: loop.rat: unknown key");
  }
}

TEST(Config, WrongTypeAndNonFiniteNumbersAreErrors) {
  double v = 0;
  auto a = duo::config::load_section_text("gain: fast\n", "a.yaml");
  EXPECT_THROW(a.read("gain", v), ConfigError);
  auto b = duo::config::load_section_text("gain: .nan\n", "b.yaml");
  EXPECT_THROW(b.read("gain", v), ConfigError);
  EXPECT_THROW(duo::config::load_section_text("gain: [1,\n", "c.yaml"), ConfigError);
  EXPECT_THROW(duo::config::load_section_file("/nonexistent/config.yaml"), ConfigError);
  auto d = duo::config::load_section_text("k: 1\n", "d.yaml");
  EXPECT_THROW(d.require<double>("missing"), ConfigError);
}

TEST(Domain, FlagThenDuoThenRosThenZero) {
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
