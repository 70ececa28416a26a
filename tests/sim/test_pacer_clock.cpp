// --speed parsing, the pacer's schedule and the simulated clock the servos live on.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "duo/sim/pacer.hpp"
#include "duo/sim/sim_clock.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;

TEST(SpeedTest, ParsesNumbersAndMax) {
  EXPECT_EQ(parse_speed("max"), std::nullopt);
  EXPECT_DOUBLE_EQ(*parse_speed("1"), 1.0);
  EXPECT_DOUBLE_EQ(*parse_speed("20.5"), 20.5);
}

TEST(SpeedTest, RefusesWhatIsNotAPositiveNumber) {
  for (const char* bad :
       {"", "0", "-2", "fast", "3x", "nan", "inf", "Max", "1e-9", "1e308", "5000", "1e400"}) {
    try {
      parse_speed(bad);
      FAIL() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--speed"), std::string::npos);
    }
  }
}

TEST(PacerTest, DueTimesScaleWithTheSpeed) {
  Pacer pacer(4.0);
  const auto t0 = Pacer::Clock::now();
  pacer.start(10.0, t0);
  EXPECT_EQ(pacer.due(10.0), t0);
  EXPECT_EQ(pacer.due(12.0) - t0, std::chrono::duration_cast<Pacer::Clock::duration>(500ms));
}

TEST(PacerTest, UnpacedNeverWaits) {
  Pacer pacer(std::nullopt);
  pacer.start(0.0);
  EXPECT_TRUE(pacer.wait_until_due(1e6, [] { return false; }));
}

TEST(PacerTest, WaitsUntilDueAndHonoursStop) {
  Pacer pacer(1.0);
  const auto t0 = Pacer::Clock::now();
  pacer.start(0.0, t0);
  EXPECT_TRUE(pacer.wait_until_due(0.02, [] { return false; }));
  EXPECT_GE(Pacer::Clock::now(), t0 + 20ms);  // it did not return early
  // A stop request ends a long wait within a slice.
  EXPECT_FALSE(pacer.wait_until_due(3600.0, [] { return true; }));
}

TEST(PacerTest, ReanchorsWhenFarBehind) {
  Pacer pacer(1.0, 100ms);
  pacer.start(0.0, Pacer::Clock::now() - 10s);  // ten seconds late
  EXPECT_TRUE(pacer.wait_until_due(0.001, [] { return false; }));
  EXPECT_EQ(pacer.resets(), 1u);
}

TEST(SimClockTest, MovesOnlyForwardWhenSet) {
  SimClock clock;
  EXPECT_EQ(clock.now(), 0ns);
  clock.set(5ms);
  clock.set(1ms);  // ignored
  EXPECT_EQ(clock.now(), 5ms);
}

TEST(SimClockTest, AnInstantAlreadyPassedIsNotWaitedFor) {
  SimClock clock(1e-6);  // so slow that any wait would outlast the test
  clock.set(5ms);
  clock.sleep_until(3ms);  // returns at once
  EXPECT_EQ(clock.now(), 5ms);
}

TEST(SimClockTest, ASleeperWaitsNoLongerThanTheDelayAtTheRunsSpeed) {
  // The simulation is stuck (nobody sets the clock): a 20 ms reply delay at --speed 1 still
  // ends after about 20 ms of wall time, not never.
  SimClock clock(1.0);
  const auto t0 = std::chrono::steady_clock::now();
  clock.sleep_until(20ms);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 20ms);
  EXPECT_EQ(clock.now(), 0ns);  // sleeping does not move simulated time
}

TEST(SimClockTest, AtMaxSpeedNobodyWaits) {
  SimClock clock(std::nullopt);
  clock.sleep_until(std::chrono::hours(1));  // returns at once
  EXPECT_EQ(clock.now(), 0ns);
}

TEST(SimClockTest, ReleaseFreesEverySleeper) {
  SimClock clock(1.0);
  std::atomic<bool> woke{false};
  std::thread sleeper([&] {
    clock.sleep_until(std::chrono::hours(1));
    woke = true;
  });
  clock.release();
  EXPECT_TRUE(test::wait_until([&] { return woke.load(); }, 2000ms));
  sleeper.join();
  clock.sleep_until(std::chrono::hours(2));  // returns at once after release
}

}  // namespace
}  // namespace duo::sim
