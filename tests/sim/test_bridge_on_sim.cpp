// The real duo-bridge on the simulator's pty: a fixed wheel_torque command on DDS goes through
// the bridge's XM430 driver, the emulated servos and the physics, and the ground-truth pose
// shows the robot accelerating as the dynamics predict.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

#include "duo/hardware_bridge/control_table.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/sim/params.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// A room with nothing in the left robot's way; the right robot far enough away that a 2.5 m
// net stays slack while the left one drives 1 m.
constexpr const char* kScenario = R"(name: bridge-on-sim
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

struct PoseSample {
  double t, x, y, phi;
};

TEST(BridgeOnSimTest, AFixedTorqueMovesTheRobotAsTheDynamicsPredict) {
  if (!fs::exists(test::bin("duo-bridge"))) {
    GTEST_SKIP() << "duo-bridge is not built (" << test::bin("duo-bridge")
                 << " missing): the hardware bridge program is needed for this test";
  }
  test::DomainLease domain;
  const fs::path dir = fs::temp_directory_path() / ("duo-sim-bridge-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml") << kScenario;

  services::Node node("bridge_on_sim_test", "/duo/left", domain.id());
  std::mutex mutex;
  std::vector<PoseSample> poses;
  auto pose_sub = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "pose", services::QosProfile::sensor(), [&](const geometry_msgs::msg::PoseStamped& m) {
        const auto& q = m.pose().orientation();
        std::lock_guard lock(mutex);
        poses.push_back({services::to_seconds(m.header().stamp()), m.pose().position().x(),
                         m.pose().position().y(), 2 * std::atan2(q.z(), q.w())});
      });
  auto torque_pub = node.create_publisher<duo_msgs::msg::WheelTorque>(
      "wheel_torque", services::QosProfile::reliable());

  test::Process sim({test::bin("duo-sim"), (dir / "scenario.yaml").string(), "--pty-dir",
                     (dir / "pty").string(), "--domain", std::to_string(domain.id())});
  ASSERT_TRUE(test::wait_until([&] { return sim.out().find("ready") != std::string::npos; }, 20s))
      << sim.err();
  test::Process bridge({test::bin("duo-bridge"), "--robot", "left", "--port",
                        (dir / "pty" / "left").string(), "--domain", std::to_string(domain.id())});
  ASSERT_TRUE(torque_pub->wait_for_subscribers(1, 20s)) << bridge.err();

  // A torque the servos can represent exactly (a whole number of Goal Current units), so the
  // prediction does not carry the quantisation.
  namespace x = hardware_bridge::xm430;
  const double tau = 14 * x::kCurrentUnitA * x::kTorqueConstantNmPerA;  // ~0.049 N m
  std::uint32_t seq = 0;
  const bool moved = test::wait_until(
      [&] {
        duo_msgs::msg::WheelTorque cmd;
        cmd.stamp() = services::now_stamp();
        cmd.left(tau);
        cmd.right(tau);
        cmd.seq(++seq);
        torque_pub->publish(cmd);
        std::lock_guard lock(mutex);
        return !poses.empty() && poses.back().x > 2.1;
      },
      30s, 10ms);
  ASSERT_TRUE(moved) << "the robot did not drive 1.1 m\nbridge:\n"
                     << bridge.err() << "\nsim:\n"
                     << sim.err();

  // Fit x(t) = x0 + v0 t + a t^2 / 2 over the part after the start transient (the bridge
  // needs a few cycles to start) and before the end.
  std::vector<PoseSample> window;
  {
    std::lock_guard lock(mutex);
    for (const auto& p : poses) {
      if (p.x > 1.2 && p.x < 2.0) window.push_back(p);
    }
  }
  ASSERT_GE(window.size(), 20u);
  Eigen::MatrixXd A(window.size(), 3);
  Eigen::VectorXd b(window.size());
  const double t0 = window.front().t;
  for (std::size_t i = 0; i < window.size(); ++i) {
    const double t = window[i].t - t0;
    A.row(i) << 1.0, t, 0.5 * t * t;
    b(i) = window[i].x;
  }
  const Eigen::Vector3d fit = A.colPivHouseholderQr().solve(b);
  const SimRobot rp = make_sim_robot(RobotDescription{}, RobotParams{});  // duo-sim's defaults
  const NetParams np;
  // m a = 2 tau / r - C_rr m g - F_net, where the slack net's drag F_net lies between 0 and
  // its links' whole floor friction (25 x 2 g x 0.2 x g = 0.1 N, about 4 % of the push).
  const double push = 2 * tau / rp.wheel_radius - rp.rolling_resistance * rp.mass * 9.81;
  const double net_drag_max = 25 * np.link_mass * np.floor_friction * 9.81;
  const double a_free = push / rp.mass;
  const double a_dragged = (push - net_drag_max) / rp.mass;
  EXPECT_GT(fit(2), 0.97 * a_dragged) << "fitted acceleration; free " << a_free;
  EXPECT_LT(fit(2), 1.03 * a_free) << "fitted acceleration; dragged " << a_dragged;
  RecordProperty("fitted_acceleration", std::to_string(fit(2)));
  RecordProperty("predicted_acceleration_range",
                 std::to_string(a_dragged) + " .. " + std::to_string(a_free));
  // Straight: the wheels agree; only the net's sideways pull on the back yaws it a little.
  for (const auto& p : window) {
    EXPECT_NEAR(p.y, 3.0, 0.02);
    EXPECT_NEAR(p.phi, 0.0, 0.05);
  }

  bridge.signal(SIGTERM);
  EXPECT_TRUE(bridge.wait(10s).has_value());
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s), std::optional<int>(0)) << sim.err();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace duo::sim
