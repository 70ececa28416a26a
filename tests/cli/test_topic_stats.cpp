// duo topic hz|bw's statistics (cli/src/graph/topic_stats.*) from synthetic arrival times.
#include <gtest/gtest.h>

#include "graph/topic_stats.hpp"

namespace {

using duo::cli::graph::BandwidthStats;
using duo::cli::graph::BandwidthWindow;
using duo::cli::graph::RateStats;
using duo::cli::graph::RateWindow;
using namespace std::chrono_literals;

TEST(RateWindow, NothingBeforeTheSecondArrival) {
  RateWindow w(10);
  EXPECT_FALSE(w.stats());
  w.add(1s);
  EXPECT_FALSE(w.stats());
  w.add(1s + 10ms);
  ASSERT_TRUE(w.stats());
  EXPECT_DOUBLE_EQ(w.stats()->rate, 100.0);
  EXPECT_EQ(w.stats()->window, 2u);
}

TEST(RateWindow, MinMaxAndPopulationStdDevOfThePeriods) {
  RateWindow w(10);
  // Periods 9, 11, 9, 11 ms: mean 10 ms, std dev 1 ms.
  auto t = 0ms;
  w.add(t);
  for (const auto p : {9ms, 11ms, 9ms, 11ms}) w.add(t += p);
  const auto s = w.stats();
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->rate, 100.0, 1e-9);
  EXPECT_NEAR(s->min_s, 0.009, 1e-12);
  EXPECT_NEAR(s->max_s, 0.011, 1e-12);
  EXPECT_NEAR(s->std_dev_s, 0.001, 1e-12);
  EXPECT_EQ(s->window, 5u);
}

TEST(RateWindow, KeepsOnlyTheLastNPeriods) {
  RateWindow w(3);
  auto t = 0ms;
  w.add(t);
  w.add(t += 100ms);  // slow, then pushed out by three fast periods
  for (int i = 0; i < 3; ++i) w.add(t += 20ms);
  const auto s = w.stats();
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->rate, 50.0, 1e-9);
  EXPECT_NEAR(s->max_s, 0.020, 1e-12);
  EXPECT_EQ(s->window, 4u);
  EXPECT_EQ(w.arrivals(), 5u);
}

TEST(RateWindow, FormatsAsRos2TopicHz) {
  EXPECT_EQ(duo::cli::graph::format_rate(RateStats{100.0123, 0.0091, 0.0112, 0.000314, 101}),
            "average rate: 100.012\n\tmin: 0.009s max: 0.011s std dev: 0.00031s window: 101\n");
}

TEST(BandwidthWindow, BytesOverTheTimeSinceTheFirstArrivalInTheWindow) {
  BandwidthWindow w(3);
  EXPECT_FALSE(w.stats(1s));
  w.add(0s, 100);
  EXPECT_FALSE(w.stats(0s));  // no time has passed yet
  w.add(1s, 300);
  w.add(2s, 200);
  w.add(3s, 400);  // pushes out the 100 at 0 s
  const auto s = w.stats(4s);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->bytes_per_s, 900.0 / 3.0);  // since 1 s
  EXPECT_DOUBLE_EQ(s->mean_bytes, 300.0);
  EXPECT_EQ(s->min_bytes, 200u);
  EXPECT_EQ(s->max_bytes, 400u);
  EXPECT_EQ(s->messages, 3u);
}

TEST(BandwidthWindow, FormatsAsRos2TopicBwInOneThousandBasedUnit) {
  using duo::cli::graph::format_bandwidth;
  EXPECT_EQ(
      format_bandwidth(BandwidthStats{400, 40, 40, 40, 10}),
      "400.00 B/s from 10 messages\n\tMessage size mean: 40.00 B min: 40.00 B max: 40.00 B\n");
  EXPECT_EQ(
      format_bandwidth(BandwidthStats{12340, 123.4, 120, 130, 100}),
      "12.34 KB/s from 100 messages\n\tMessage size mean: 0.12 KB min: 0.12 KB max: 0.13 KB\n");
  EXPECT_EQ(
      format_bandwidth(BandwidthStats{2.5e6, 25000, 25000, 25000, 100}),
      "2.50 MB/s from 100 messages\n\tMessage size mean: 0.03 MB min: 0.03 MB max: 0.03 MB\n");
}

}  // namespace
