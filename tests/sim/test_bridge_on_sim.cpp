// The real duo-bridge on the simulator's pty: a fixed wheel_torque command on DDS goes through
// the bridge's XM430 driver, the emulated servos and the physics, and the ground-truth pose
// shows the robot accelerating as the dynamics predict, then cruising at the speed the
// servos' speed-torque line leaves it (the XM430-W210's 77 rev/min at 12 V: 0.266 m/s).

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
  // prediction does not carry the quantisation; small, so that the robot takes a while to
  // reach its top speed.
  namespace x = hardware_bridge::xm430;
  const double tau = 4 * x::kCurrentUnitA * x::kTorqueConstantNmPerA;  // ~0.014 N m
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

  //! Least squares of x(t) over the samples with x in (from, to): {x0, v0, a} when
  //! `quadratic`, else {x0, v}.
  const auto fit_over = [&](double from, double to, bool quadratic) {
    std::vector<PoseSample> window;
    {
      std::lock_guard lock(mutex);
      for (const auto& p : poses) {
        if (p.x > from && p.x < to) window.push_back(p);
      }
    }
    EXPECT_GE(window.size(), 20u) << "samples with x in (" << from << ", " << to << ")";
    const int terms = quadratic ? 3 : 2;
    Eigen::MatrixXd A(window.size(), terms);
    Eigen::VectorXd b(window.size());
    const double t0 = window.empty() ? 0.0 : window.front().t;
    for (std::size_t i = 0; i < window.size(); ++i) {
      const double t = window[i].t - t0;
      A(i, 0) = 1.0;
      A(i, 1) = t;
      if (quadratic) A(i, 2) = 0.5 * t * t;
      b(i) = window[i].x;
    }
    // Straight: the wheels agree; only the net's sideways pull on the back yaws it a little.
    for (const auto& p : window) {
      EXPECT_NEAR(p.y, 3.0, 0.02);
      EXPECT_NEAR(p.phi, 0.0, 0.05);
    }
    return Eigen::VectorXd(A.colPivHouseholderQr().solve(b));
  };

  const SimRobot rp = make_sim_robot(RobotDescription{}, RobotParams{});  // duo-sim's defaults
  const NetParams np;
  // m a = 2 tau / r - C_rr m g - F_net, where the slack net's drag F_net lies between 0 and
  // its links' whole floor friction (25 x 2 g x 0.2 x g = 0.1 N).
  const double rolling = rp.rolling_resistance * rp.mass * 9.81;
  const double net_drag_max = 25 * np.link_mass * np.floor_friction * 9.81;
  const double push = 2 * tau / rp.wheel_radius - rolling;
  const double a_free = push / rp.mass;
  const double a_dragged = (push - net_drag_max) / rp.mass;
  // The first 7 cm, after the start transient (the bridge needs a few cycles to start): below
  // 0.2 m/s, where the servos still deliver the whole goal.
  const double a = fit_over(1.01, 1.08, true)(2);
  EXPECT_GT(a, 0.97 * a_dragged) << "fitted acceleration; free " << a_free;
  EXPECT_LT(a, 1.03 * a_free) << "fitted acceleration; dragged " << a_dragged;
  RecordProperty("fitted_acceleration", std::to_string(a));
  RecordProperty("predicted_acceleration_range",
                 std::to_string(a_dragged) + " .. " + std::to_string(a_free));

  // Then no faster than the line lets it: each wheel's torque 3.0 N m (1 - w / w_no_load)
  // balances the rolling resistance and the net's drag (the goal is far above that).
  const double no_load = x::kNoLoadSpeedRadPerS * rp.wheel_radius;
  const auto cruise = [&](double load) {
    return no_load * (1 - load * rp.wheel_radius / 2 / x::kStallTorqueNm);
  };
  const double v = fit_over(1.6, 2.0, false)(1);
  EXPECT_GT(v, 0.99 * cruise(rolling + net_drag_max)) << "cruising speed; no load " << no_load;
  EXPECT_LT(v, 1.01 * cruise(rolling)) << "cruising speed; no load " << no_load;
  RecordProperty("cruising_speed", std::to_string(v));

  bridge.signal(SIGTERM);
  EXPECT_TRUE(bridge.wait(10s).has_value());
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s), std::optional<int>(0)) << sim.err();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace duo::sim
