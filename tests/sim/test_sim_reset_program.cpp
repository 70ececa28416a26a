// `duo sim reset` against a running duo-sim: refused (exit 1) while a wheel is driven through
// the pty, done (exit 0) once it is not, the published pose back at the scenario's start and
// the serial line unbroken; exit 2 naming the service when no simulator answers.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>

#include "duo/hardware_bridge/bridge_config.hpp"
#include "duo/hardware_bridge/dynamixel_bus.hpp"
#include "duo/hardware_bridge/serial_port.hpp"
#include "duo/hardware_bridge/wheel_driver.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace hb = hardware_bridge;

constexpr const char* kScenario = R"(name: reset-program
map: {resolution: 0.05, size: [6.0, 4.0]}
objects:
  - {position: [5.0, 0.5]}
start:
  left:  [1.0, 3.0, 0.0]
  right: [1.0, 1.0, 0.0]
goal:
  left:  [4.0, 3.0, 0.0]
  right: [4.0, 1.0, 0.0]
robot: {radius: 0.21}
net: {length: 2.5}
)";

// The bridge's own XM430 driver on the simulator's pty (timing not under test).
struct Driver {
  explicit Driver(const std::string& port)
      : bus(std::make_unique<hb::SerialPort>(port, 1'000'000), 50ms),
        wheels(bus, hb::driver_config({}, {})) {
    wheels.initialize();
  }
  hb::DynamixelBus bus;
  hb::WheelDriver wheels;
};

struct Pose {
  double x{0}, y{0};
};

class SimResetProgramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("duo-sim-reset-program-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "scenario.yaml") << kScenario;
    node_ = std::make_unique<services::Node>("sim_reset_test", "/duo", domain_.id());
    pose_ = node_->create_subscription<geometry_msgs::msg::PoseStamped>(
        "/duo/left/pose", services::QosProfile::sensor(),
        [this](const geometry_msgs::msg::PoseStamped& m) {
          std::lock_guard lock(mutex_);
          latest_ = Pose{m.pose().position().x(), m.pose().position().y()};
        });
    sim_ = std::make_unique<test::Process>(std::vector<std::string>{
        test::bin("duo-sim"), (dir_ / "scenario.yaml").string(), "--pty-dir",
        (dir_ / "pty").string(), "--domain", std::to_string(domain_.id())});
    ASSERT_TRUE(
        test::wait_until([&] { return sim_->out().find("ready") != std::string::npos; }, 20s))
        << sim_->err();
  }
  void TearDown() override {
    sim_->signal(SIGTERM);
    EXPECT_EQ(sim_->wait(10s), std::optional<int>(0)) << sim_->err();
    fs::remove_all(dir_);
  }

  std::optional<Pose> pose() {
    std::lock_guard lock(mutex_);
    return latest_;
  }
  std::vector<std::string> reset_argv() const {
    return {test::bin("duo"), "sim", "reset", "--domain", std::to_string(domain_.id()),
            "--timeout",      "20"};
  }

  test::DomainLease domain_;
  fs::path dir_;
  std::unique_ptr<services::Node> node_;
  std::shared_ptr<services::Subscription<geometry_msgs::msg::PoseStamped>> pose_;
  std::unique_ptr<test::Process> sim_;
  std::mutex mutex_;
  std::optional<Pose> latest_;
};

TEST_F(SimResetProgramTest, RefusedWhileDrivenThenPutsTheRobotBackWithTheLineUnbroken) {
  Driver driver((dir_ / "pty" / "left").string());
  ASSERT_TRUE(test::wait_until(
      [&] {
        driver.wheels.cycle(0.03, 0.03);
        const auto p = pose();
        return p && p->x > 1.3;
      },
      30s))
      << "the robot did not drive: the test proves nothing\n"
      << sim_->err();

  // Driven all along (the driver keeps cycling, so the Bus Watchdog never trips): refused.
  {
    test::Process reset(reset_argv());
    ASSERT_TRUE(test::wait_until(
        [&] {
          driver.wheels.cycle(0.03, 0.03);
          return !reset.running();
        },
        30s));
    EXPECT_EQ(reset.wait(1s), std::optional<int>(1)) << reset.out() << reset.err();
    EXPECT_NE(reset.out().find("refused: the left robot's left wheel (servo 1) is driven"),
              std::string::npos)
        << reset.out();
  }
  const auto far = pose();
  ASSERT_TRUE(far && far->x > 1.3);

  // The mission ends: zero current. The reset is done and the pose comes back.
  hb::CycleResult before;
  ASSERT_TRUE(test::wait_until(
      [&] {
        before = driver.wheels.cycle(0.0, 0.0);
        return before.ok && std::abs(before.wheels[0].velocity) < 1e-9 &&
               std::abs(before.wheels[1].velocity) < 1e-9;
      },
      30s))
      << "the robot did not come to rest";
  const auto r = test::run(reset_argv(), 30s);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("done: reset-program: robots, net and 1 objects back at the start"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(test::wait_until(
      [&] {
        const auto p = pose();
        return p && std::abs(p->x - 1.0) < 1e-3 && std::abs(p->y - 3.0) < 1e-3;
      },
      10s))
      << "the published pose is not back at the start: " << pose()->x << ", " << pose()->y;

  // The same serial line answers, the encoders where they were: no jump, no reopen.
  const hb::CycleResult after = driver.wheels.cycle(0.0, 0.0);
  ASSERT_TRUE(after.ok);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(after.wheels[i].angle, before.wheels[i].angle, 2 * M_PI / 4096 + 1e-9) << i;
  }
  EXPECT_NE(sim_->err().find("back at the start"), std::string::npos) << sim_->err();
}

TEST(SimResetNoSimulatorTest, ExitsTwoNamingTheService) {
  test::DomainLease empty;
  const auto r = test::run({test::bin("duo"), "sim", "reset", "--domain",
                            std::to_string(empty.id()), "--timeout", "0.5"},
                           30s);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("/duo/sim/reset"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is duo-sim running on domain " + std::to_string(empty.id())),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace duo::sim
