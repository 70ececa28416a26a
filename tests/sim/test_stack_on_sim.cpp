// The real stack on the simulator, closed loop: duo-sim, a duo-bridge per robot on its pty and
// a duo-controller per robot. A straight-line plan for both robots is published on /duo/plan;
// both track it and end at their goals, as `duo demo` will run a mission.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::vector<duo_msgs::msg::TrajectoryPoint> straight(double x0, double y, double length, int points,
                                                     double step_time) {
  std::vector<duo_msgs::msg::TrajectoryPoint> out;
  for (int i = 0; i < points; ++i) {
    duo_msgs::msg::TrajectoryPoint p;
    p.t(i * step_time);
    p.x(x0 + length * i / (points - 1));
    p.y(y);
    p.phi(0.0);
    out.push_back(p);
  }
  return out;
}

TEST(StackOnSimTest, BothControllersTrackAStraightPlanThroughBridgesAndServos) {
  for (const char* program : {"duo-bridge", "duo-controller"}) {
    if (!fs::exists(test::bin(program))) {
      GTEST_SKIP() << program << " is not built (" << test::bin(program)
                   << " missing): the closed loop needs it";
    }
  }
  test::DomainLease domain;
  const std::string dom = std::to_string(domain.id());
  const fs::path dir = fs::temp_directory_path() / ("duo-sim-stack-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path lab8 = fs::path(DUO_SOURCE_DIR) / "scenarios" / "lab-8.yaml";

  services::Node node("stack_test", "/duo", domain.id());
  std::mutex mutex;
  std::map<std::string, duo_msgs::msg::ControllerStatus> status;
  auto status_cb = [&](const duo_msgs::msg::ControllerStatus& m) {
    std::lock_guard lock(mutex);
    status[m.robot()] = m;
  };
  auto left_status = node.create_subscription<duo_msgs::msg::ControllerStatus>(
      "left/controller_status", services::QosProfile::reliable(), status_cb);
  auto right_status = node.create_subscription<duo_msgs::msg::ControllerStatus>(
      "right/controller_status", services::QosProfile::reliable(), status_cb);
  auto left_pose = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "left/pose", services::QosProfile::sensor());
  auto right_pose = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "right/pose", services::QosProfile::sensor());
  auto plan_pub =
      node.create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", services::QosProfile::latched());

  test::Process sim({test::bin("duo-sim"), lab8.string(), "--net-length", "1.45", "--pty-dir",
                     (dir / "pty").string(), "--domain", dom});
  ASSERT_TRUE(test::wait_until([&] { return sim.out().find("ready") != std::string::npos; }, 20s))
      << sim.err();
  std::vector<std::unique_ptr<test::Process>> stack;
  for (const char* robot : {"left", "right"}) {
    stack.push_back(std::make_unique<test::Process>(
        std::vector<std::string>{test::bin("duo-bridge"), "--robot", robot, "--port",
                                 (dir / "pty" / robot).string(), "--domain", dom}));
    stack.push_back(std::make_unique<test::Process>(
        std::vector<std::string>{test::bin("duo-controller"), "--robot", robot, "--domain", dom}));
  }
  const auto all_idle = [&] {
    std::lock_guard lock(mutex);
    return status.size() == 2;
  };
  ASSERT_TRUE(test::wait_until(all_idle, 30s)) << "no controller_status from both agents";

  // lab-8's start poses, 0.8 m straight ahead in 16 s (0.05 m/s), starting 2 s from now.
  const double step_time = 0.2;
  const int points = 81;
  duo_msgs::msg::DuoPlan plan;
  plan.header().stamp() = services::now_stamp();
  plan.header().frame_id("map");
  plan.plan_id(1);
  plan.scenario("lab-8");
  plan.left_robot("left");
  plan.right_robot("right");
  plan.start_time() =
      services::stamp_from_seconds(services::to_seconds(services::now_stamp()) + 2.0);
  plan.step_time(step_time);
  plan.net_length(1.45);
  plan.d_min(0.42);
  plan.d_rest(0.9);
  plan.left() = straight(0.6, 2.05, 0.8, points, step_time);
  plan.right() = straight(0.6, 1.45, 0.8, points, step_time);
  plan_pub->publish(plan);

  const auto finished = [&] {
    std::lock_guard lock(mutex);
    for (const auto& [robot, s] : status) {
      if (s.state() == "stopped") return true;  // a failure: stop waiting, report below
      if (s.state() != "done" && s.state() != "holding") return false;
    }
    return status.size() == 2;
  };
  ASSERT_TRUE(test::wait_until(finished, 60s)) << "the plan did not finish";
  {
    std::lock_guard lock(mutex);
    for (const auto& [robot, s] : status) {
      EXPECT_NE(s.state(), "stopped") << robot << ": " << s.reason();
      EXPECT_EQ(s.plan_id(), 1u) << robot;
      EXPECT_LT(s.tracking_error_max(), 0.10) << robot;
      RecordProperty(robot + "_tracking_rms_m", std::to_string(s.tracking_error_rms()));
      RecordProperty(robot + "_tracking_max_m", std::to_string(s.tracking_error_max()));
    }
  }
  // Both at their goals (success in cli.md: within 0.10 m), seen by the simulator.
  const auto l = *left_pose->latest();
  const auto r = *right_pose->latest();
  EXPECT_NEAR(l.pose().position().x(), 1.4, 0.10);
  EXPECT_NEAR(l.pose().position().y(), 2.05, 0.10);
  EXPECT_NEAR(r.pose().position().x(), 1.4, 0.10);
  EXPECT_NEAR(r.pose().position().y(), 1.45, 0.10);

  for (auto& p : stack) p->signal(SIGTERM);
  for (auto& p : stack) EXPECT_TRUE(p->wait(10s).has_value());
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s), std::optional<int>(0)) << sim.err();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace duo::sim
