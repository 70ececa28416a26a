// The emulated servos on the pty, driven by the bridge's own XM430 driver: Goal Current comes
// out as wheel torque with the right signs (the right wheel mounted mirrored), and the
// simulated wheels come back as Present Position/Velocity.

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "duo/hardware_bridge/bridge_config.hpp"
#include "duo/hardware_bridge/dynamixel_bus.hpp"
#include "duo/hardware_bridge/serial_port.hpp"
#include "duo/hardware_bridge/wheel_driver.hpp"
#include "duo/sim/simulation.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;
namespace hb = hardware_bridge;

core::Scenario open_scenario() {
  core::Scenario s;
  s.name = "servo-link";
  s.grid = core::OccupancyGrid(120, 120, 0.05);
  s.start_left = core::Pose2{2.0, 4.0, 0.0};
  s.start_right = core::Pose2{2.0, 1.0, 0.0};
  return s;
}

// The simulation at real time on its own thread; the latest left-robot state is kept.
class RunningSimulation {
 public:
  explicit RunningSimulation(SimulationOptions options = {})
      : sim_(open_scenario(), 0.0, SimParams{}, options) {
    SimulationOutputs outputs;
    outputs.pose = [this](Side side, const RobotState& s, double) {
      if (side != Side::kLeft) return;
      std::lock_guard lock(mutex_);
      left_ = s;
      ++samples_;
    };
    thread_ = std::thread([this, outputs] { sim_.run([this] { return !stop_; }, outputs); });
  }
  ~RunningSimulation() {
    stop_ = true;
    thread_.join();
  }
  RobotState left() {
    std::lock_guard lock(mutex_);
    return left_;
  }
  Simulation& sim() { return sim_; }
  int samples() {
    std::lock_guard lock(mutex_);
    return samples_;
  }

 private:
  Simulation sim_;
  std::mutex mutex_;
  RobotState left_;
  int samples_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Driver {
  explicit Driver(const std::string& port)
      : bus(std::make_unique<hb::SerialPort>(port, 1'000'000), 50ms),  // timing is not under test
        wheels(bus, hb::driver_config({}, {})) {                       // the built-in robot
    wheels.initialize();
  }
  hb::DynamixelBus bus;
  hb::WheelDriver wheels;
};

TEST(ServoLinkTest, EqualGoalCurrentsDriveForwardStraight) {
  RunningSimulation rs;
  Driver driver(rs.sim().port(Side::kLeft));
  hb::CycleResult last;
  // Command 0.01 N m on both wheels every ~2 ms until the robot has rolled 0.2 m.
  ASSERT_TRUE(test::wait_until(
      [&] {
        last = driver.wheels.cycle(0.01, 0.01);
        return rs.left().pose.x > 2.2;
      },
      20s));
  const RobotState s = rs.left();
  EXPECT_NEAR(s.pose.phi, 0.0, 0.01);
  EXPECT_NEAR(s.pose.y, 4.0, 0.005);
  // The torque reached each wheel in the forward sense (after the current quantisation).
  EXPECT_NEAR(s.wheels[0].torque, 0.01, 0.002);
  EXPECT_NEAR(s.wheels[1].torque, 0.01, 0.002);
  // The driver reads both wheels forward, as far as the robot rolled.
  ASSERT_TRUE(last.ok);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(last.wheels[i].velocity, 0.0) << i;
    EXPECT_NEAR(last.wheels[i].angle, 0.2 / 0.033, 0.3 * 0.2 / 0.033) << i;
  }
}

TEST(ServoLinkTest, OppositeGoalCurrentsTurnTheRobotTheWayTheSignsSay) {
  RunningSimulation rs;
  Driver driver(rs.sim().port(Side::kLeft));
  // Left wheel forward, right wheel back: a clockwise (negative) turn on the spot.
  ASSERT_TRUE(test::wait_until(
      [&] {
        driver.wheels.cycle(0.03, -0.03);
        return rs.left().pose.phi < -0.2;
      },
      20s));
  const RobotState s = rs.left();
  EXPECT_LT(s.omega, 0.0);
  EXPECT_LT((s.pose.position() - core::Vec2(2.0, 4.0)).norm(), 0.01);
}

TEST(ServoLinkTest, NoGoalCurrentNoTorque) {
  RunningSimulation rs;
  Driver driver(rs.sim().port(Side::kLeft));
  // Zero current for 0.2 s of simulated time (20 pose samples).
  ASSERT_TRUE(test::wait_until(
      [&] {
        driver.wheels.cycle(0.0, 0.0);
        return rs.samples() >= 20;
      },
      20s));
  const RobotState s = rs.left();
  EXPECT_DOUBLE_EQ(s.wheels[0].torque, 0.0);
  EXPECT_DOUBLE_EQ(s.wheels[1].torque, 0.0);
  EXPECT_NEAR(s.pose.x, 2.0, 1e-9);
}

TEST(ServoLinkTest, PtyLinksExistWhileRunningAndAreRemovedAfter) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("duo-sim-links-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SimulationOptions options;
  options.pty_dir = dir;
  {
    RunningSimulation rs(options);
    EXPECT_EQ(rs.sim().port(Side::kLeft), (dir / "left").string());
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "left"));
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "right"));
    EXPECT_EQ(std::filesystem::read_symlink(dir / "right").string(), rs.sim().device(Side::kRight));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "left"));
  EXPECT_FALSE(std::filesystem::exists(dir / "right"));
  std::filesystem::remove_all(dir);
}

// Every thread of this process by its SCHED_FIFO priority (0 for normal scheduling), from
// /proc/self/task/*/stat: policy and rt_priority are its 41st and 40th fields.
std::multiset<int> fifo_priorities() {
  std::multiset<int> out;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream in(task.path() / "stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // from field 3, the state
    std::vector<std::string> f{"pid", "comm"};
    for (std::string v; fields >> v;) f.push_back(v);
    if (f.size() < 41) continue;
    out.insert(std::stoi(f[40]) == SCHED_FIFO ? std::stoi(f[39]) : 0);
  }
  return out;
}

bool realtime_allowed() {
  bool ok = false;
  std::thread probe([&] {
    sched_param p{};
    p.sched_priority = 1;
    ok = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  });
  probe.join();
  return ok;
}

TEST(ServoLinkTest, ServoAndPhysicsThreadsRunAtTheirRealTimePriorities) {
  if (!realtime_allowed()) GTEST_SKIP() << "this system refuses SCHED_FIFO (no CAP_SYS_NICE)";
  SimulationOptions options;
  options.threads = {.servos = 47, .physics = 33};
  RunningSimulation rs(options);
  ASSERT_TRUE(test::wait_until([&] { return rs.samples() > 0; }, 10s));  // the loop is running
  ASSERT_TRUE(test::wait_until([&] { return fifo_priorities().count(47) == 2; }, 10s))
      << "one answering thread per robot at 47";
  EXPECT_EQ(fifo_priorities().count(33), 1u) << "the physics loop at 33";
}

TEST(ServoLinkTest, UnpacedPhysicsNeverRunsRealTime) {
  SimulationOptions options;
  options.speed = std::nullopt;  // --speed max: it would spin at the priority
  options.threads = {.servos = 0, .physics = 33};
  RunningSimulation rs(options);
  ASSERT_TRUE(test::wait_until([&] { return rs.samples() > 10; }, 10s));
  EXPECT_EQ(fifo_priorities().count(33), 0u);
}

}  // namespace
}  // namespace duo::sim
