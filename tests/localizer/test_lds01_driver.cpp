// The LDS-01 driver against the emulated LDS-01 on a pty: revolutions come out as they went
// in, 'b' starts and 'e' stops the stream, and a port that goes away (closed, silent, never
// there) is reopened with 'b' sent again.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "duo/lds_emulation/emulated_lds01.hpp"
#include "duo/localizer/lds01_driver.hpp"
#include "duo/test/wait.hpp"
#include "lds01_stream.hpp"

namespace duo::localizer {
namespace {

using namespace std::chrono_literals;
using test::distinct_readings;
using Readings = std::array<Reading, kReadingsPerRevolution>;

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("lds01-driver-" + std::to_string(::getpid()) + "-" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

//! The scanner's head: pushes revolution n = 0, 1, ... (distinct_readings(n)) at 300 rpm, a
//! packet's six readings at the instant of its sixth (so the emulator sends it then), and
//! notes the host time of each revolution's reading 0. It paces itself on the steady clock,
//! as the real motor does; the tests wait on what the driver delivers, never on it.
class Scanner {
 public:
  explicit Scanner(EmulatedLds01& lds) : lds_(lds) {
    thread_ = std::thread([this] { run(); });
  }
  ~Scanner() {
    stop_ = true;
    thread_.join();
  }
  //! Host time [s] of revolution n's reading 0, as pushed.
  double start_of(std::size_t n) {
    std::lock_guard lock(mutex_);
    return n < starts_.size() ? starts_[n] : 0.0;
  }

  static constexpr double kPeriod = 0.2;

 private:
  void run() {
    const auto t0 = std::chrono::steady_clock::now();
    const double host0 = system_seconds();
    const auto packet_time = std::chrono::duration<double>(kPeriod / 60);
    for (int packet = 0; !stop_; ++packet) {
      const int n = packet / 60;
      const int k = packet % 60;
      if (k == 0) {
        std::lock_guard lock(mutex_);
        starts_.push_back(host0 + n * kPeriod);
      }
      // Reading 6k+j taken at its instant: the packet is complete at the sixth's instant.
      std::this_thread::sleep_until(t0 +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        packet_time * (packet + 1) - packet_time / 6));
      const Readings r = distinct_readings(n % 50);
      for (int j = 0; j < 6; ++j) lds_.push(r[static_cast<std::size_t>(6 * k + j)]);
    }
  }

  EmulatedLds01& lds_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<double> starts_;
  std::thread thread_;
};

//! What the driver hands on.
struct Received {
  std::mutex mutex;
  std::vector<Revolution> revolutions;
  std::vector<std::pair<bool, std::string>> states;
  std::size_t count() {
    std::lock_guard lock(mutex);
    return revolutions.size();
  }
  bool saw_state(bool connected, const std::string& part) {
    std::lock_guard lock(mutex);
    for (const auto& [c, why] : states) {
      if (c == connected && why.find(part) != std::string::npos) return true;
    }
    return false;
  }
};

Lds01DriverOptions options_for(const std::string& port) {
  Lds01DriverOptions o;
  o.port = port;
  o.reconnect_backoff_min = 0.02;
  o.reconnect_backoff_max = 0.2;
  return o;
}

std::unique_ptr<Lds01Driver> driver_into(Received& got, Lds01DriverOptions options) {
  return std::make_unique<Lds01Driver>(
      std::move(options),
      [&got](const Revolution& r) {
        std::lock_guard lock(got.mutex);
        got.revolutions.push_back(r);
      },
      [&got](bool connected, const std::string& why) {
        std::lock_guard lock(got.mutex);
        got.states.emplace_back(connected, why);
      });
}

TEST(Lds01Driver, RevolutionsComeOutAsTheyWentIn) {
  const auto dir = scratch_dir();
  EmulatedLds01 lds({.link = dir / "left-lidar"});
  Received got;
  auto driver = driver_into(got, options_for(lds.port()));
  ASSERT_TRUE(duo::test::wait_until([&] { return lds.streaming(); }, 5s))
      << "no 'b' from the driver";
  EXPECT_EQ(lds.stats().starts, 1u);
  {
    Scanner scanner(lds);
    ASSERT_TRUE(duo::test::wait_until([&] { return got.count() >= 5; }, 10s));
    std::lock_guard lock(got.mutex);
    for (std::size_t n = 0; n < 5; ++n) {
      const Revolution& r = got.revolutions[n];
      const Readings want = distinct_readings(static_cast<int>(n));
      for (int i = 0; i < kReadingsPerRevolution; ++i) {
        const auto& w = want[static_cast<std::size_t>(i)];
        ASSERT_NEAR(r.readings[static_cast<std::size_t>(i)].range, w.range, 0.0005)
            << "revolution " << n << " reading " << i;
        ASSERT_EQ(r.readings[static_cast<std::size_t>(i)].intensity, w.intensity);
      }
      EXPECT_EQ(r.missing_packets, 0);
      EXPECT_DOUBLE_EQ(r.rpm, 300.0);
      // Stamped on the host clock: never before the reading was taken (less the estimate's
      // 1.8 ms of transfer time the pty does not take), late only by the host's latency.
      const double truth = scanner.start_of(n);
      EXPECT_GE(r.start_time, truth - 0.003) << n;
      EXPECT_LE(r.start_time, truth + 0.1) << n;
      std::cout << "revolution " << n << ": start_time - truth = " << (r.start_time - truth) * 1000
                << " ms\n";
    }
  }
  const auto s = driver->stats();
  EXPECT_TRUE(s.connected);
  EXPECT_EQ(s.opens, 1u);
  EXPECT_EQ(s.reconnects, 0u);
  EXPECT_EQ(s.decoder.packets_rejected, 0u);
  EXPECT_EQ(s.decoder.bytes_skipped, 0u);
  EXPECT_TRUE(got.saw_state(true, lds.port()));
  std::filesystem::remove_all(dir);
}

TEST(Lds01Driver, StopSendsEAndTheBytesStop) {
  EmulatedLds01 lds;
  Received got;
  auto driver = driver_into(got, options_for(lds.port()));
  ASSERT_TRUE(duo::test::wait_until([&] { return lds.streaming(); }, 5s));
  driver->stop();
  ASSERT_TRUE(duo::test::wait_until([&] { return !lds.streaming(); }, 5s)) << "no 'e' on stop";
  const auto before = lds.stats();
  EXPECT_EQ(before.stops, 1u);
  for (const auto& r : distinct_readings()) lds.push(r);
  const auto after = lds.stats();
  EXPECT_EQ(after.bytes_out, before.bytes_out);  // the motor is off: nothing is sent
  EXPECT_EQ(after.packets_silent, before.packets_silent + 60);
  driver->stop();  // idempotent
}

TEST(Lds01Driver, ReconnectsAfterThePtyIsClosedAndReopened) {
  const auto dir = scratch_dir();
  EmulatedLds01 lds({.link = dir / "right-lidar"});
  Received got;
  auto driver = driver_into(got, options_for(lds.port()));
  ASSERT_TRUE(duo::test::wait_until([&] { return lds.streaming(); }, 5s));
  Scanner scanner(lds);
  ASSERT_TRUE(duo::test::wait_until([&] { return got.count() >= 2; }, 10s));
  lds.unplug();
  ASSERT_TRUE(duo::test::wait_until([&] { return got.saw_state(false, "hung up"); }, 5s))
      << driver->stats().last_error;
  EXPECT_FALSE(driver->stats().connected);
  // While unplugged the port cannot be opened: the failures are counted, not thrown.
  ASSERT_TRUE(duo::test::wait_until([&] { return driver->stats().open_failures >= 2; }, 5s));
  const std::size_t before = got.count();
  lds.plug();
  ASSERT_TRUE(duo::test::wait_until([&] { return lds.streaming(); }, 5s))
      << "no 'b' after reopening";
  EXPECT_EQ(lds.stats().starts, 2u);
  ASSERT_TRUE(duo::test::wait_until([&] { return got.count() >= before + 2; }, 10s));
  const auto s = driver->stats();
  EXPECT_TRUE(s.connected);
  EXPECT_EQ(s.reconnects, 1u);
  EXPECT_GE(s.losses, 1u);
  EXPECT_EQ(s.opens, 2u);
  std::lock_guard lock(got.mutex);
  EXPECT_EQ(got.revolutions.back().missing_packets, 0);
  std::filesystem::remove_all(dir);
}

TEST(Lds01Driver, ASilentScannerIsReopenedAndStartedAgain) {
  EmulatedLds01 lds;
  Received got;
  auto options = options_for(lds.port());
  options.silence_timeout = 0.2;
  auto driver = driver_into(got, options);
  // Nothing is pushed: the port is open but silent.
  ASSERT_TRUE(duo::test::wait_until([&] { return lds.stats().starts >= 2; }, 5s));
  const auto s = driver->stats();
  EXPECT_GE(s.losses, 1u);
  EXPECT_NE(s.last_error.find("no bytes from the LDS-01"), std::string::npos) << s.last_error;
  EXPECT_TRUE(got.saw_state(false, "for 0.2 s"));
}

TEST(Lds01Driver, APortThatIsNotThereIsRetried) {
  const std::string port = "/nonexistent/lds01-" + std::to_string(::getpid());
  Received got;
  auto driver = driver_into(got, options_for(port));
  ASSERT_TRUE(duo::test::wait_until([&] { return driver->stats().open_failures >= 3; }, 5s));
  EXPECT_FALSE(driver->stats().connected);
  EXPECT_NE(driver->stats().last_error.find(port), std::string::npos);
  // Reported once, not once per attempt.
  std::lock_guard lock(got.mutex);
  ASSERT_EQ(got.states.size(), 1u);
  EXPECT_FALSE(got.states[0].first);
}

TEST(Lds01Driver, AConsumerThatThrowsDoesNotEndTheReading) {
  EmulatedLds01 lds;
  std::atomic<int> calls{0};
  Lds01Driver driver(options_for(lds.port()), [&](const Revolution&) {
    if (calls.fetch_add(1) == 0) throw std::runtime_error("the consumer's own failure");
  });
  ASSERT_TRUE(duo::test::wait_until([&] { return lds.streaming(); }, 5s));
  Scanner scanner(lds);
  ASSERT_TRUE(duo::test::wait_until([&] { return calls.load() >= 2; }, 10s));
  EXPECT_EQ(driver.stats().losses, 0u);
}

TEST(Lds01Driver, BadOptionsAreRefused) {
  const auto make = [](Lds01DriverOptions o) { Lds01Driver d(std::move(o), {}); };
  Lds01DriverOptions o = options_for("/dev/null");
  o.port.clear();
  EXPECT_THROW(make(o), std::invalid_argument);
  o = options_for("/dev/null");
  o.baud = 230401;
  EXPECT_THROW(make(o), std::invalid_argument);
  o = options_for("/dev/null");
  o.silence_timeout = 0;
  EXPECT_THROW(make(o), std::invalid_argument);
  o = options_for("/dev/null");
  o.reconnect_backoff_min = 3;
  EXPECT_THROW(make(o), std::invalid_argument);
}

}  // namespace
}  // namespace duo::localizer
