// The clock offset of the mission preflight: NTP's estimator on made-up exchanges, the
// test-only DUO_TEST_CLOCK_SHIFT_MS, and the estimate over DDS against a real duo-controller
// with and without a shifted clock.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "duo/services/clock_sync.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::services {
namespace {

using namespace std::chrono_literals;
using ns = std::chrono::nanoseconds;

// An exchange with a server `offset` ahead of the client: `out` on the way there, `back` on
// the way back, `busy` in the server.
ClockSample exchange(ns t1, ns offset, ns out, ns busy, ns back) {
  ClockSample s;
  s.t1 = t1;
  s.t2 = t1 + out + offset;
  s.t3 = s.t2 + busy;
  s.t4 = t1 + out + busy + back;
  return s;
}

TEST(ClockEstimatorTest, ASymmetricDelayGivesTheExactOffset) {
  for (const ns offset : {ns(0), ns(50ms), ns(-37ms), ns(123456789)}) {
    const ClockSample s = exchange(ns(1'700'000'000s), offset, 400us, 3ms, 400us);
    EXPECT_EQ(s.offset(), offset);
    EXPECT_EQ(s.delay(), ns(800us));
  }
}

TEST(ClockEstimatorTest, AnAsymmetricDelayIsOffByHalfTheDifferenceAtMostHalfTheRoundTrip) {
  const ns offset = 20ms;
  for (const auto& [out, back] : std::vector<std::pair<ns, ns>>{
           {1ms, 9ms}, {9ms, 1ms}, {0ms, 10ms}, {10ms, 0ms}, {3ms, 4ms}}) {
    const ClockSample s = exchange(ns(1'700'000'000s), offset, out, 2ms, back);
    EXPECT_EQ(s.delay(), out + back);
    EXPECT_EQ(s.offset() - offset, (out - back) / 2);
    EXPECT_LE(std::chrono::abs(s.offset() - offset), s.delay() / 2);
  }
}

TEST(ClockEstimatorTest, TheSampleWithTheSmallestDelayIsChosen) {
  const ns t0 = 1'700'000'000s;
  const ns offset = -12ms;
  std::vector<ClockSample> samples{
      exchange(t0, offset, 5ms, 1ms, 1ms),             // delay 6 ms, off by 2 ms
      exchange(t0 + 10ms, offset, 300us, 4ms, 500us),  // delay 0.8 ms, off by -0.1 ms
      exchange(t0 + 20ms, offset, 2ms, 0ms, 7ms),      // delay 9 ms
  };
  const auto best = best_clock_sample(samples);
  ASSERT_TRUE(best);
  EXPECT_EQ(best->t1, t0 + 10ms);
  const ClockEstimate e = estimate_from_samples("/x/clock", samples);
  ASSERT_TRUE(e.ok()) << e.error;
  EXPECT_EQ(e.offset, offset - 100us);
  EXPECT_EQ(e.round_trip, ns(800us));
  EXPECT_EQ(e.uncertainty(), ns(400us));
  EXPECT_EQ(e.samples, 3);
  EXPECT_DOUBLE_EQ(e.offset_ms(), -12.1);
}

TEST(ClockEstimatorTest, ExchangesThatMakeNoSenseAreLeftOutAndNoneIsAnErrorNamingTheService) {
  const ns t0 = 1'700'000'000s;
  ClockSample stepped = exchange(t0, 0ms, 1ms, 1ms, 1ms);
  stepped.t4 = t0 - 1s;  // the client's clock stepped back mid-exchange
  ClockSample reversed = exchange(t0, 0ms, 1ms, 1ms, 1ms);
  std::swap(reversed.t2, reversed.t3);  // replied before it received
  const ClockSample good = exchange(t0, 5ms, 2ms, 1ms, 2ms);
  EXPECT_EQ(best_clock_sample({stepped, reversed, good})->t2, good.t2);
  const ClockEstimate none = estimate_from_samples("/duo/left/bridge/clock", {stepped, reversed});
  EXPECT_FALSE(none.ok());
  EXPECT_NE(none.error.find("/duo/left/bridge/clock"), std::string::npos) << none.error;
  EXPECT_FALSE(estimate_from_samples("/duo/left/bridge/clock", {}).ok());
}

TEST(ClockShiftTest, TheVariableTakesANumberOfMillisecondsAndRefusesAnythingElse) {
  EXPECT_EQ(parse_clock_shift("50"), ns(50ms));
  EXPECT_EQ(parse_clock_shift("-12.5"), ns(-12500us));
  EXPECT_EQ(parse_clock_shift("0"), ns(0));
  for (const char* bad : {"", "fifty", "50ms", "nan", "inf", "1e9", " 5x"}) {
    try {
      parse_clock_shift(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("DUO_TEST_CLOCK_SHIFT_MS="), std::string::npos)
          << e.what();
    }
  }
}

// duo-controller --robot left on its own domain, its clock shifted by `shift_ms` (none: empty).
class ControllerClock {
 public:
  ControllerClock(int domain, const std::string& shift_ms)
      : process_(
            {test::bin("duo-controller"), "--robot", "left", "--domain", std::to_string(domain)},
            shift_ms.empty()
                ? std::map<std::string, std::string>{}
                : std::map<std::string, std::string>{{"DUO_TEST_CLOCK_SHIFT_MS", shift_ms}}) {}
  ~ControllerClock() {
    process_.signal(SIGTERM);
    process_.wait(10s);
  }
  test::Process& process() { return process_; }

 private:
  test::Process process_;
};

ClockEstimate estimate_on(int domain) {
  Node node("clock_test", "/duo", domain);
  return estimate_clock_offset(node, "/duo/left/controller/clock", 20, 20s);
}

TEST(ClockSyncProcessTest, AControllerShiftedBy50MsIsMeasured50MsAhead) {
  if (!std::filesystem::exists(test::bin("duo-controller"))) {
    GTEST_SKIP() << test::bin("duo-controller") << " is not built";
  }
  test::DomainLease domain;
  ControllerClock controller(domain.id(), "50");
  const ClockEstimate e = estimate_on(domain.id());
  ASSERT_TRUE(e.ok()) << e.error << "\n" << controller.process().err();
  RecordProperty("offset_ms", std::to_string(e.offset_ms()));
  RecordProperty("round_trip_ms", std::to_string(e.round_trip_ms()));
  EXPECT_EQ(e.service, "/duo/left/controller/clock");
  // Within the estimate's own bound (half its round trip, plus stamping), and a few ms at most.
  EXPECT_NEAR(e.offset_ms(), 50.0, 1.0 + e.round_trip_ms() / 2);
  EXPECT_NEAR(e.offset_ms(), 50.0, 5.0) << "round trip " << e.round_trip_ms() << " ms";
  EXPECT_GE(e.samples, 1);
  // It said so, loudly, at its start.
  EXPECT_NE(controller.process().err().find("DUO_TEST_CLOCK_SHIFT_MS=50: THIS PROCESS'S WALL "
                                            "CLOCK IS SHIFTED 50 ms ahead of"),
            std::string::npos)
      << controller.process().err();
}

TEST(ClockSyncProcessTest, AControllerWithoutTheShiftIsWithinAFewMillisecondsOfUs) {
  if (!std::filesystem::exists(test::bin("duo-controller"))) {
    GTEST_SKIP() << test::bin("duo-controller") << " is not built";
  }
  test::DomainLease domain;
  ControllerClock controller(domain.id(), "");
  const ClockEstimate e = estimate_on(domain.id());
  ASSERT_TRUE(e.ok()) << e.error << "\n" << controller.process().err();
  EXPECT_NEAR(e.offset_ms(), 0.0, 1.0 + e.round_trip_ms() / 2);
  EXPECT_NEAR(e.offset_ms(), 0.0, 5.0) << "round trip " << e.round_trip_ms() << " ms";
  EXPECT_EQ(controller.process().err().find("SHIFTED"), std::string::npos);
}

TEST(ClockSyncProcessTest, ABadShiftIsAStartupErrorNamingTheVariable) {
  if (!std::filesystem::exists(test::bin("duo-controller"))) {
    GTEST_SKIP() << test::bin("duo-controller") << " is not built";
  }
  test::DomainLease domain;
  const auto r = test::run(
      {test::bin("duo-controller"), "--robot", "left", "--domain", std::to_string(domain.id())},
      20s, {{"DUO_TEST_CLOCK_SHIFT_MS", "fifty"}});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "error: DUO_TEST_CLOCK_SHIFT_MS='fifty': expected a number of milliseconds in "
            "[-3600000, 3600000] (a test-only option)\n");
}

TEST(ClockSyncProcessTest, NoServerIsAnErrorNamingTheService) {
  test::DomainLease domain;
  Node node("clock_test", "/duo", domain.id());
  const ClockEstimate e = estimate_clock_offset(node, "/duo/right/bridge/clock", 5, 300ms);
  EXPECT_FALSE(e.ok());
  EXPECT_NE(e.error.find("/duo/right/bridge/clock"), std::string::npos) << e.error;
}

}  // namespace
}  // namespace duo::services
