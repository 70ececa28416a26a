// duo-fake-duo: a test stand-in for the simulator and both hardware bridges. It integrates
// each robot's full dynamics (controller::Plant) under the wheel torques it receives and
// publishes each robot's pose (ground truth) and wheel odometry at 100 Hz. A new plan on
// /duo/plan puts each robot at its trajectory's first point. Like the bridge, it zeroes a
// robot's wheels when its commands stop for 100 ms.
//
// With --pose-topic true_pose the ground truth goes to /duo/<robot>/true_pose instead, and a
// second instance started with --relay republishes it on /duo/<robot>/pose: a pose publisher
// that is its own process (as the simulator or SLAM is), which a test can kill alone.
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/common/rate_loop.hpp"
#include "duo/controller/plant.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"

namespace {

using duo::services::QosProfile;
using Clock = std::chrono::steady_clock;
namespace ctl = duo::controller;

struct Robot {
  std::string name;
  ctl::Plant plant{ctl::RobotParams::table_one(), ctl::Vec3::Zero()};
  ctl::Vec2 tau{ctl::Vec2::Zero()};  // (right, left)
  Clock::time_point tau_time{};
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::WheelTorque>> torque_sub;
  std::shared_ptr<duo::services::Publisher<geometry_msgs::msg::PoseStamped>> pose_pub;
  std::shared_ptr<duo::services::Publisher<nav_msgs::msg::Odometry>> odom_pub;
};

void place(Robot& r, const duo_msgs::msg::TrajectoryPoint& p) {
  r.plant = ctl::Plant(ctl::RobotParams::table_one(), {p.x(), p.y(), p.phi()});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fake robots for controller tests: plant dynamics, pose and odometry",
               "duo-fake-duo"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  double period_ms = 2.0;
  std::string pose_topic = "pose";
  bool relay = false;
  app.add_option("--period-ms", period_ms, "physics step [ms]")->check(CLI::PositiveNumber);
  app.add_option("--pose-topic", pose_topic,
                 "where the ground-truth pose goes (under /duo/<robot>/)");
  app.add_flag("--relay", relay, "only republish /duo/<robot>/true_pose on /duo/<robot>/pose");
  return duo::app::run(app, argc, argv, common, [&] {
    duo::app::install_signal_handlers();
    auto log = duo::log::get("fake_duo");
    if (relay) {
      duo::services::Node node("fake_localiser", "/duo", duo::app::resolve_domain(common.domain));
      std::vector<std::shared_ptr<duo::services::Publisher<geometry_msgs::msg::PoseStamped>>> pubs;
      std::vector<std::shared_ptr<duo::services::Subscription<geometry_msgs::msg::PoseStamped>>>
          subs;
      for (const std::string name : {"left", "right"}) {
        auto pub = node.create_publisher<geometry_msgs::msg::PoseStamped>("/duo/" + name + "/pose",
                                                                          QosProfile::sensor());
        pubs.push_back(pub);
        subs.push_back(node.create_subscription<geometry_msgs::msg::PoseStamped>(
            "/duo/" + name + "/true_pose", QosProfile::sensor(),
            [pub](const geometry_msgs::msg::PoseStamped& m) { pub->publish(m); }));
      }
      duo::app::notify_ready();
      while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(100))) {
      }
      return 0;
    }
    duo::services::Node node("fake_duo", "/duo", duo::app::resolve_domain(common.domain));
    std::mutex mutex;
    std::map<std::string, Robot> robots;
    for (const std::string name : {"left", "right"}) {
      Robot& r = robots[name];
      r.name = name;
      r.pose_pub = node.create_publisher<geometry_msgs::msg::PoseStamped>(
          "/duo/" + name + "/" + pose_topic, QosProfile::sensor());
      r.odom_pub = node.create_publisher<nav_msgs::msg::Odometry>("/duo/" + name + "/odom",
                                                                  QosProfile::sensor());
      r.torque_sub = node.create_subscription<duo_msgs::msg::WheelTorque>(
          "/duo/" + name + "/wheel_torque", QosProfile::reliable(1),
          [&, name](const duo_msgs::msg::WheelTorque& m) {
            std::lock_guard lock(mutex);
            robots[name].tau = {m.right(), m.left()};
            robots[name].tau_time = Clock::now();
          });
    }
    std::uint32_t plan_id = 0;
    bool have_plan = false;
    auto plan_sub = node.create_subscription<duo_msgs::msg::DuoPlan>(
        "/duo/plan", QosProfile::latched(1), [&](const duo_msgs::msg::DuoPlan& m) {
          std::lock_guard lock(mutex);
          if (have_plan && m.plan_id() == plan_id) return;
          have_plan = true;
          plan_id = m.plan_id();
          if (robots.count(m.left_robot()) && !m.left().empty()) {
            place(robots[m.left_robot()], m.left().front());
          }
          if (robots.count(m.right_robot()) && !m.right().empty()) {
            place(robots[m.right_robot()], m.right().front());
          }
          log->info("plan {}: robots placed at their start", plan_id);
        });

    const double dt = period_ms * 1e-3;
    const int publish_every = std::max(1, static_cast<int>(0.01 / dt + 0.5));  // 100 Hz
    duo::common::RateLoop loop(std::chrono::microseconds(static_cast<long>(period_ms * 1e3)));
    long cycle = 0;
    std::thread physics([&] {
      loop.run([&](Clock::time_point now) {
        std::lock_guard lock(mutex);
        for (auto& [name, r] : robots) {
          const bool fresh = now - r.tau_time < std::chrono::milliseconds(100);
          r.plant.step(fresh ? r.tau : ctl::Vec2::Zero(), dt);
          if (cycle % publish_every != 0) continue;
          geometry_msgs::msg::PoseStamped pose;
          pose.header().stamp() = duo::services::now_stamp();
          pose.header().frame_id("map");
          pose.pose().position().x(r.plant.q().x());
          pose.pose().position().y(r.plant.q().y());
          pose.pose().orientation().z(std::sin(0.5 * r.plant.q().z()));
          pose.pose().orientation().w(std::cos(0.5 * r.plant.q().z()));
          r.pose_pub->publish(pose);
          nav_msgs::msg::Odometry odom;
          odom.header().stamp() = pose.header().stamp();
          odom.twist().twist().linear().x(r.plant.v().x());
          odom.twist().twist().angular().z(r.plant.v().y());
          r.odom_pub->publish(odom);
        }
        ++cycle;
        return true;
      });
    });
    duo::app::notify_ready();
    while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(100))) {
    }
    loop.stop();
    physics.join();
    return 0;
  });
}
