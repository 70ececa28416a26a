// duo-controller: one robot's trajectory-tracking agent (issue 7, cli.md). A thin shell over
// duo::controller::Agent: DDS in, the 100 Hz loop on its own thread, DDS out.
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cstring>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "duo/controller/agent.hpp"
#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"
#include "duo/common/rate_loop.hpp"
#include "duo/services/time.hpp"
#include "messages.hpp"

namespace {

using duo::services::QosProfile;
using Clock = std::chrono::steady_clock;
namespace ctl = duo::controller;

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

int run_agent(const std::string& robot, const std::optional<std::string>& controller_kind,
              const duo::app::CommonOptions& common) {
  auto log = duo::log::get("controller");
  duo::app::install_signal_handlers();
  ctl::AgentConfig config = ctl::load_agent_config(duo::config::load_section_file(common.config));
  config.robot = robot;
  if (controller_kind) config.controller = *controller_kind;
  ctl::Agent agent(config);  // validates: std::invalid_argument -> exit 2
  const std::string partner = config.partner_name();

  duo::services::Node node("controller", "/duo/" + robot, duo::app::resolve_domain(common.domain));
  auto torque_pub =
      node.create_publisher<duo_msgs::msg::WheelTorque>("wheel_torque", QosProfile::reliable(1));
  auto status_pub = node.create_publisher<duo_msgs::msg::ControllerStatus>(
      "controller_status", QosProfile::reliable(1));

  // Every call into the agent holds this lock; callbacks only hand their sample over.
  std::mutex mutex;
  std::condition_variable pose_arrived;
  std::uint64_t pose_seq = 0;
  duo::common::PeriodRecorder recorder;  // the control loop's periods

  const auto publish_status = [&](const ctl::AgentStatus& s) {
    status_pub->publish(ctl::app::to_message(s, robot, recorder.snapshot()));
  };

  auto plan_sub = node.create_subscription<duo_msgs::msg::DuoPlan>(
      "/duo/plan", QosProfile::latched(1), [&](const duo_msgs::msg::DuoPlan& m) {
        try {
          std::unique_lock lock(mutex);
          const auto decision = agent.offer_plan(ctl::app::to_agent_plan(m), wall_seconds(),
                                                 Clock::now());
          if (!decision.accepted) {
            // Refusals are reported at once, whatever the agent is doing.
            ctl::AgentStatus s = agent.status();
            s.reason = decision.reason;
            lock.unlock();
            publish_status(s);
          } else {
            log->info("{}", decision.reason);
          }
        } catch (const std::exception& e) {
          log->error("plan {}: {}", m.plan_id(), e.what());
        }
      });
  auto pose_sub = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "pose", QosProfile::sensor(), [&](const geometry_msgs::msg::PoseStamped& m) {
        {
          std::lock_guard lock(mutex);
          agent.on_pose(ctl::app::to_pose(m), duo::services::to_seconds(m.header().stamp()),
                        Clock::now());
          ++pose_seq;
        }
        pose_arrived.notify_one();
      });
  std::shared_ptr<duo::services::Subscription<nav_msgs::msg::Odometry>> odom_sub;
  std::shared_ptr<duo::services::Subscription<sensor_msgs::msg::JointState>> joint_sub;
  if (config.velocity_source == "odom") {
    odom_sub = node.create_subscription<nav_msgs::msg::Odometry>(
        "odom", QosProfile::sensor(), [&](const nav_msgs::msg::Odometry& m) {
          std::lock_guard lock(mutex);
          agent.on_velocity(ctl::app::to_velocity(m), Clock::now());
        });
  } else {
    joint_sub = node.create_subscription<sensor_msgs::msg::JointState>(
        "joint_states", QosProfile::sensor(), [&](const sensor_msgs::msg::JointState& m) {
          const auto v = ctl::app::to_velocity(m, config.left_joint, config.right_joint,
                                               config.mrac.model);
          if (!v) return;  // a sample without both wheels is ignored; staleness catches it
          std::lock_guard lock(mutex);
          agent.on_velocity(*v, Clock::now());
        });
  }
  auto stop_sub = node.create_subscription<duo_msgs::msg::Stop>(
      "/duo/stop", QosProfile::reliable(10), [&](const duo_msgs::msg::Stop& m) {
        std::lock_guard lock(mutex);
        agent.on_stop(m.engage(), m.who(), m.why(), Clock::now());
      });
  auto partner_sub = node.create_subscription<duo_msgs::msg::ControllerStatus>(
      "/duo/" + partner + "/controller_status", QosProfile::reliable(1),
      [&](const duo_msgs::msg::ControllerStatus& m) {
        std::lock_guard lock(mutex);
        agent.on_partner_status(m.state(), m.reason(), Clock::now());
      });

  // The loop, on its own thread: one cycle per fresh pose, computed the moment the pose
  // arrives (so the torque follows the pose by the computation, not by up to a period), and a
  // cycle on the last pose extrapolated by the wheel odometry whenever no pose has come for a
  // period (1.25 periods right after a pose, so a 100 Hz pose stream with jitter drives the
  // loop by itself instead of racing it). A fixed-phase RateLoop would add up to a period of
  // latency whenever the pose phase drifts across its slot boundary.
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / config.rate_hz));
  const auto status_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / config.status_rate_hz));
  std::atomic<bool> stopping{false};
  std::atomic<bool> loop_failed{false};
  std::uint32_t seq = 0;
  std::thread loop_thread([&] {
    try {
      std::uint64_t used_pose = 0;
      auto deadline = Clock::now() + period;
      auto last = Clock::time_point{};
      auto next_status = Clock::now();
      while (!stopping.load()) {
        ctl::AgentOutput out;
        std::optional<ctl::AgentStatus> status;
        bool fresh = false;
        Clock::time_point now;
        {
          std::unique_lock lock(mutex);
          pose_arrived.wait_until(lock, deadline,
                                  [&] { return pose_seq != used_pose || stopping.load(); });
          if (stopping.load()) break;
          fresh = pose_seq != used_pose;
          used_pose = pose_seq;
          now = Clock::now();
          out = agent.step(now, wall_seconds());
          if (now >= next_status) status = agent.status();
        }
        duo_msgs::msg::WheelTorque cmd;
        cmd.stamp() = duo::services::now_stamp();
        cmd.left(out.torque.left);
        cmd.right(out.torque.right);
        cmd.seq(seq++);
        if (out.from_pose) cmd.pose_stamp() = duo::services::stamp_from_seconds(out.pose_stamp);
        torque_pub->publish(cmd);
        if (last != Clock::time_point{}) {
          recorder.record(std::chrono::duration<double>(now - last).count());
          if (now - last > 2 * period) recorder.count_overrun();
        }
        last = now;
        deadline = now + (fresh ? period * 5 / 4 : period);
        if (status) {
          publish_status(*status);
          duo::app::notify_watchdog();
          next_status = now + status_period;
        }
      }
    } catch (const std::exception& e) {
      log->critical("control loop failed: {}", e.what());
      loop_failed = true;
      duo::app::request_shutdown();
    }
  });

  if (config.realtime_priority > 0) {
    sched_param param{};
    param.sched_priority = config.realtime_priority;
    const int rc = pthread_setschedparam(loop_thread.native_handle(), SCHED_FIFO, &param);
    if (rc != 0) {
      log->warn("controller.realtime_priority {}: SCHED_FIFO refused ({}); running with normal "
                "scheduling", config.realtime_priority, std::strerror(rc));
    }
  }
  log->info("{} agent up ({} controller, partner {}, domain {})", robot, config.controller,
            partner, node.domain_id());
  duo::app::notify_ready();
  while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
  }
  duo::app::notify_stopping();
  {
    std::lock_guard lock(mutex);
    stopping = true;
  }
  pose_arrived.notify_all();
  loop_thread.join();
  // Leave the wheels with a zero command, whatever the last cycle sent.
  duo_msgs::msg::WheelTorque zero;
  zero.stamp() = duo::services::now_stamp();
  zero.seq(seq);
  torque_pub->publish(zero);
  log->info("{} agent stopped", robot);
  return loop_failed ? duo::app::kExitFailed : duo::app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TetherDuo controller agent: tracks one robot's share of the duo's plan",
               "duo-controller"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  std::string robot;
  std::optional<std::string> controller;
  app.add_option("--robot", robot, "the robot this agent drives (left|right)")->required();
  app.add_option("--controller", controller, "mrac|model (default: the config's)")
      ->check(CLI::IsMember({"mrac", "model"}));
  return duo::app::run(app, argc, argv, common, [&] { return run_agent(robot, controller, common); });
}
