// The simulator's LDS-01: ranges at the expected angles in a known room (a flipped angle
// convention or a wrong mounting offset fails), the other robot seen, the readings taken at
// their instants, noise and dropout statistics, and the whole chain over the pty into the
// project's own driver, 'e' honoured.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <thread>
#include <vector>

#include "duo/localizer/lds01_driver.hpp"
#include "duo/sim/lidar_link.hpp"
#include "duo/sim/simulation.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;
using core::Pose2;
using localizer::Reading;
constexpr double kPi = std::numbers::pi;

// A room 4 m x 3 m: the map's border is its walls (outside the map is an obstacle).
core::OccupancyGrid room() { return core::OccupancyGrid(80, 60, 0.05); }

// The other robot, far out of the way (outside the room).
const Pose2 kAway{100.0, 100.0, 0.0};

LidarLinkOptions noiseless() {
  LidarLinkOptions o = LidarLinkOptions::of(LidarParams{}, RobotDescription{});
  o.params.range_noise = 0.0;
  return o;
}

TEST(LidarLinkTest, RangesInAKnownRoomAtTheExpectedAngles) {
  LidarLink lidar(Side::kLeft, room(), noiseless());
  // Facing +x at (2.0, 1.0): the scanner sits 0.064 m behind the axle, at (1.936, 1.0).
  const Pose2 east{2.0, 1.0, 0.0};
  // Reading i points i degrees clockwise from the robot's heading.
  const auto range = [&](int i, const Pose2& pose) { return lidar.true_range(i, pose, kAway); };
  EXPECT_NEAR(range(0, east), 4.0 - 1.936, 1e-9);            // ahead: the wall at x = 4
  EXPECT_NEAR(range(90, east), 1.0, 1e-9);                   // clockwise = to the right: y = 0
  EXPECT_NEAR(range(180, east), 1.936, 1e-9);                // behind: x = 0
  EXPECT_NEAR(range(270, east), 2.0, 1e-9);                  // to the left: y = 3
  EXPECT_NEAR(range(45, east), 1.0 * std::sqrt(2.0), 1e-9);  // ahead right, to y = 0
  // Facing +y (north) at the same point: the mounting offset turns with the robot, so the
  // scanner is at (2.0, 0.936).
  const Pose2 north{2.0, 1.0, kPi / 2};
  EXPECT_NEAR(range(0, north), 3.0 - 0.936, 1e-9);  // ahead: y = 3
  EXPECT_NEAR(range(90, north), 2.0, 1e-9);         // to the right: x = 4
  EXPECT_NEAR(range(180, north), 0.936, 1e-9);      // behind: y = 0
  EXPECT_NEAR(range(270, north), 2.0, 1e-9);        // to the left: x = 0
  // What measure reports without noise is the same, with the description's intensity.
  const Reading r = lidar.measure(90, north, kAway);
  EXPECT_NEAR(r.range, 2.0, 1e-9);
  EXPECT_EQ(r.intensity, LidarLink::kIntensity);
}

TEST(LidarLinkTest, TheMountingPoseIsTheDescriptions) {
  RobotDescription robot;
  robot.scanner = MountPose{0.1, 0.05, kPi / 2};  // ahead, to the left, turned to face left
  auto o = LidarLinkOptions::of(LidarParams{}, robot);
  o.params.range_noise = 0;
  LidarLink lidar(Side::kLeft, room(), o);
  const Pose2 east{2.0, 1.0, 0.0};
  const Pose2 s = lidar.scanner_pose(east);
  EXPECT_NEAR(s.x, 2.1, 1e-12);
  EXPECT_NEAR(s.y, 1.05, 1e-12);
  EXPECT_NEAR(lidar.true_range(0, east, kAway), 3.0 - 1.05, 1e-9);  // its forward: +y
  EXPECT_NEAR(lidar.true_range(90, east, kAway), 4.0 - 2.1, 1e-9);  // its right: +x
}

TEST(LidarLinkTest, OutOfRangeIsNoReturn) {
  // A room of 10 m x 10 m: from its middle no wall is within 3.5 m.
  LidarLink lidar(Side::kLeft, core::OccupancyGrid(200, 200, 0.05), noiseless());
  const Pose2 middle{5.064, 5.0, 0.0};
  for (int i = 0; i < 360; i += 10) EXPECT_EQ(lidar.true_range(i, middle, kAway), 0.0) << i;
  EXPECT_EQ(lidar.measure(0, middle, kAway).range, 0.0);
  EXPECT_EQ(lidar.measure(0, middle, kAway).intensity, 0);
  // Nearer than 0.12 m is no return too: the scanner 0.1 m from the wall at x = 0.
  EXPECT_EQ(lidar.true_range(180, Pose2{0.164, 5.0, 0.0}, kAway), 0.0);
}

TEST(LidarLinkTest, TheOtherRobotIsACylinderAboutItsFootprintCentre) {
  LidarLink lidar(Side::kLeft, room(), noiseless());
  const Pose2 self{1.0, 1.5, 0.0};  // scanner at (0.936, 1.5)
  // The other robot 1.5 m ahead, facing away: its footprint centre 0.064 m behind its axle,
  // at 2.436; the cylinder's near side at 2.436 - 0.21.
  EXPECT_NEAR(lidar.true_range(0, self, Pose2{2.5, 1.5, 0.0}), 2.436 - 0.21 - 0.936, 1e-9);
  // Facing us: its centre is beyond its axle.
  EXPECT_NEAR(lidar.true_range(0, self, Pose2{2.5, 1.5, kPi}), 2.564 - 0.21 - 0.936, 1e-9);
  // To our left (reading 270): seen there, not on the right.
  const Pose2 left_of_us{0.936 + 0.064, 2.5, 0.0};  // centre (0.936, 2.5)
  EXPECT_NEAR(lidar.true_range(270, self, left_of_us), 1.0 - 0.21, 1e-9);
  EXPECT_NEAR(lidar.true_range(90, self, left_of_us), 1.5, 1e-9);  // the wall at y = 0
  // Behind a wall it is not seen: the wall is nearer.
  EXPECT_NEAR(lidar.true_range(180, self, Pose2{-1.0, 1.5, 0.0}), 0.936, 1e-9);
}

TEST(LidarLinkTest, ReadingsAreTakenAtTheirInstants) {
  LidarLink lidar(Side::kLeft, room(), noiseless());  // 300 rpm: 0.2 s a revolution
  const Pose2 p{2.0, 1.0, 0.0};
  EXPECT_EQ(lidar.next_index(), 0);
  lidar.step(0.0, p, kAway);  // reading 0 is at t = 0
  EXPECT_EQ(lidar.next_index(), 1);
  lidar.step(0.1, p, kAway);  // readings up to 0.1 s: i * 0.2 / 360 <= 0.1, i <= 180
  EXPECT_EQ(lidar.next_index(), 181);
  lidar.step(0.2, p, kAway);  // reading 0 of the next revolution
  EXPECT_EQ(lidar.next_index(), 1);
  EXPECT_NEAR(lidar.next_time(), 0.2 + 0.2 / 360, 1e-12);
  EXPECT_EQ(lidar.scanner().stats().readings, 361u);
}

TEST(LidarLinkTest, NoiseAndDropoutsAsConfiguredAndRepeatable) {
  auto o = LidarLinkOptions::of(LidarParams{}, RobotDescription{});  // 1 cm noise
  const Pose2 p{2.0, 1.0, 0.3};
  const auto errors = [&](LidarLinkOptions options) {
    LidarLink lidar(Side::kLeft, room(), options);
    std::vector<double> e;
    for (int n = 0; n < 20; ++n) {
      for (int i = 0; i < 360; ++i) {
        const double truth = lidar.true_range(i, p, kAway);
        const Reading r = lidar.measure(i, p, kAway);
        if (truth > 0.2 && truth < 3.3) e.push_back(r.range > 0 ? r.range - truth : std::nan(""));
      }
    }
    return e;
  };
  const auto e = errors(o);
  double sum = 0, sq = 0;
  for (double x : e) {
    ASSERT_FALSE(std::isnan(x));  // no dropouts by default
    sum += x;
    sq += x * x;
  }
  const double mean = sum / static_cast<double>(e.size());
  const double sd = std::sqrt(sq / static_cast<double>(e.size()) - mean * mean);
  EXPECT_GT(e.size(), 5000u);
  EXPECT_NEAR(mean, 0.0, 0.0005);  // 4 standard errors of the mean
  EXPECT_NEAR(sd, 0.01, 0.0005);
  // The same seed gives the same numbers; another seed others; the other robot its own.
  const auto again = errors(o);
  EXPECT_EQ(e, again);
  auto other_seed = o;
  other_seed.params.seed = 2;
  EXPECT_NE(errors(other_seed), e);
  // Dropouts at their probability (3 standard deviations of a binomial).
  o.params.dropout = 0.3;
  const auto d = errors(o);
  std::size_t dropped = 0;
  for (double x : d) dropped += std::isnan(x) ? 1 : 0;
  const double rate = static_cast<double>(dropped) / static_cast<double>(d.size());
  EXPECT_NEAR(rate, 0.3, 3 * std::sqrt(0.3 * 0.7 / static_cast<double>(d.size())));
}

TEST(LidarLinkTest, RefusesParamsOutOfTheirRules) {
  auto o = noiseless();
  o.params.rpm = 0;
  EXPECT_THROW(LidarLink(Side::kLeft, room(), o), config::ConfigError);
  o = noiseless();
  o.params.dropout = 1.5;
  EXPECT_THROW(LidarLink(Side::kLeft, room(), o), config::ConfigError);
}

//! What the project's driver receives.
struct Received {
  std::mutex mutex;
  std::vector<localizer::Revolution> revolutions;
  std::size_t count() {
    std::lock_guard lock(mutex);
    return revolutions.size();
  }
  localizer::Revolution at(std::size_t n) {
    std::lock_guard lock(mutex);
    return revolutions.at(n);
  }
};

std::unique_ptr<localizer::Lds01Driver> driver_on(const std::string& port, Received& got) {
  localizer::Lds01DriverOptions o;
  o.port = port;
  return std::make_unique<localizer::Lds01Driver>(o, [&got](const localizer::Revolution& r) {
    std::lock_guard lock(got.mutex);
    got.revolutions.push_back(r);
  });
}

TEST(LidarLinkTest, TheDriverReadsWhatTheRaysSawAndStopsItWithE) {
  LidarLink lidar(Side::kRight, room(), noiseless());
  Received got;
  auto driver = driver_on(lidar.port(), got);
  ASSERT_TRUE(test::wait_until([&] { return lidar.scanner().streaming(); }, 5s));
  // Simulated time in 1 ms steps, a revolution at a time (the pty is not drained faster than
  // the driver reads), the robot turning so that each revolution sees the room differently.
  for (std::size_t n = 0; n < 3; ++n) {
    const Pose2 pose{2.0, 1.0, 0.4 * static_cast<double>(n)};
    // Steps up to reading 359's instant (0.19944 s into the revolution), not yet the next
    // revolution's reading 0.
    const double start = 0.2 * static_cast<double>(n);
    for (int step = 1; step < 200; ++step) lidar.step(start + step * 0.001, pose, kAway);
    lidar.step(start + 0.1995, pose, kAway);
    ASSERT_TRUE(test::wait_until([&] { return got.count() >= n + 1; }, 5s)) << n;
    const localizer::Revolution r = got.at(n);
    EXPECT_EQ(r.missing_packets, 0);
    EXPECT_DOUBLE_EQ(r.rpm, 300.0);
    for (int i = 0; i < 360; ++i) {
      ASSERT_NEAR(r.readings[static_cast<std::size_t>(i)].range, lidar.true_range(i, pose, kAway),
                  0.0005)
          << "revolution " << n << " reading " << i;
    }
  }
  driver->stop();
  ASSERT_TRUE(test::wait_until([&] { return !lidar.scanner().streaming(); }, 5s));
  const auto before = lidar.scanner().stats();
  for (int step = 1; step <= 200; ++step)
    lidar.step(0.6 + step * 0.001, Pose2{2.0, 1.0, 0.0}, kAway);
  EXPECT_EQ(lidar.scanner().stats().bytes_out, before.bytes_out);
  EXPECT_EQ(lidar.scanner().stats().packets_silent, before.packets_silent + 60);
}

TEST(LidarLinkTest, TheSimulationRunsAScannerPerRobot) {
  core::Scenario s;
  s.name = "lidar-room";
  s.grid = room();
  s.start_left = Pose2{1.0, 2.2, 0.0};
  s.start_right = Pose2{1.0, 0.8, 0.0};
  SimulationOptions options;
  options.servos = false;
  options.lidar.range_noise = 0.0;
  Simulation sim(s, 0.0, SimParams{}, options);
  ASSERT_NE(sim.lidar_link(Side::kLeft), nullptr);
  EXPECT_EQ(sim.lidar_port(Side::kLeft), sim.lidar_device(Side::kLeft));  // no --pty-dir
  Received got;
  auto driver = driver_on(sim.lidar_port(Side::kLeft), got);
  ASSERT_TRUE(
      test::wait_until([&] { return sim.lidar_link(Side::kLeft)->scanner().streaming(); }, 5s));
  std::atomic<bool> stop{false};
  std::thread runner([&] { sim.run([&] { return !stop.load(); }, {}); });
  const bool two = test::wait_until([&] { return got.count() >= 2; }, 10s);
  stop = true;
  runner.join();
  ASSERT_TRUE(two);
  // The robots at rest where they started: the left one sees the right one to its right
  // (reading 90), 1.4 m away less the cylinder's radius.
  const localizer::Revolution r = got.at(1);
  EXPECT_EQ(r.missing_packets, 0);
  const Pose2 left = sim.world().robot(Side::kLeft).pose;
  const Pose2 right = sim.world().robot(Side::kRight).pose;
  EXPECT_NEAR(r.readings[90].range, 1.4 - 0.21, 0.002);
  for (int i = 0; i < 360; ++i) {
    ASSERT_NEAR(r.readings[static_cast<std::size_t>(i)].range,
                sim.lidar_link(Side::kLeft)->true_range(i, left, right), 0.002)
        << i;
  }
}

}  // namespace
}  // namespace duo::sim
