// duo-controller: one robot's trajectory-tracking agent (issue 7, cli.md). A thin shell over
// duo::controller::ControlLoop: DDS in, the loop on its own thread, DDS out.
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/common/relay_worker.hpp"
#include "duo/common/stop_latch.hpp"
#include "duo/controller/control_loop.hpp"
#include "duo/services/clock_sync.hpp"
#include "duo/services/node.hpp"
#include "duo/services/stop_message.hpp"
#include "duo/services/time.hpp"
#include "messages.hpp"

namespace {

using duo::services::QosProfile;
using Clock = std::chrono::steady_clock;
namespace ctl = duo::controller;

// The process's wall clock (shifted by DUO_TEST_CLOCK_SHIFT_MS in tests, as its stamps are).
double wall_seconds() { return duo::services::wall_seconds(); }

struct Options {
  std::string robot;
  std::optional<std::string> controller;
  std::optional<double> net_length;
  std::string robot_description;
};

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const auto& [kind, name] : enum_table(ctl::ControllerKind{})) names.emplace_back(name);
  return names;
}

//! defaults <- --config file <- --robot, --controller, --net-length.
ctl::AgentConfig load_config(const Options& options, const duo::app::CommonOptions& common) {
  auto config = duo::config::read_file<ctl::AgentConfig>(common.config);
  config.robot = options.robot;
  if (options.controller) {
    // CLI11 checked the name against the same table.
    config.controller.kind = *duo::config::enum_from_name<ctl::ControllerKind>(*options.controller);
  }
  if (options.net_length) config.controller.net_length = *options.net_length;
  return config;
}

//! The agent's endpoints: the publishers, and the subscriptions feeding the loop.
class AgentNode {
 public:
  AgentNode(ctl::ControlLoop& loop, const duo::RobotDescription& robot, int domain)
      : loop_(loop),
        robot_(robot),
        name_(loop.config().robot),
        node_("controller", "/duo/" + name_, domain),
        stop_latch_(name_, "controller-" + name_) {
    // The agent's last word on the stop, for newcomers (docs/control.md, "The latched stop").
    stop_relay_pub_ =
        node_.create_publisher<duo_msgs::msg::Stop>("/duo/stop", QosProfile::latched(1));
    torque_pub_ =
        node_.create_publisher<duo_msgs::msg::WheelTorque>("wheel_torque", QosProfile::reliable(1));
    status_pub_ = node_.create_publisher<duo_msgs::msg::ControllerStatus>("controller_status",
                                                                          QosProfile::reliable(1));
    subscribe_plan_and_stop();
    subscribe_pose_and_velocity();
    subscribe_partner();
    clock_ = std::make_unique<duo::services::ClockServer>(node_);  // ~/clock, for the preflight
  }

  //! The subscriptions go first: no callback may reach relays_ once it is gone.
  ~AgentNode() { subscriptions_.clear(); }
  AgentNode(const AgentNode&) = delete;
  AgentNode& operator=(const AgentNode&) = delete;

  int domain_id() const { return node_.domain_id(); }

  void publish_status(const ctl::AgentStatus& s) {
    status_pub_->publish(ctl::app::to_message(s, name_, loop_.stats()));
  }
  void publish_torque(const ctl::AgentOutput& out, std::uint32_t seq) {
    duo_msgs::msg::WheelTorque cmd;
    cmd.stamp() = duo::services::now_stamp();
    cmd.left(out.torque.left);
    cmd.right(out.torque.right);
    cmd.seq(seq);
    if (out.from_pose) cmd.pose_stamp() = duo::services::stamp_from_seconds(out.pose_stamp);
    torque_pub_->publish(cmd);
  }

 private:
  void subscribe_plan_and_stop();
  void subscribe_pose_and_velocity();
  void subscribe_partner();
  void on_stop(const duo_msgs::msg::Stop& m);
  void publish_relay();

  ctl::ControlLoop& loop_;
  duo::RobotDescription robot_;
  std::string name_;
  duo::services::Node node_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::WheelTorque>> torque_pub_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::ControllerStatus>> status_pub_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::Stop>> stop_relay_pub_;
  std::mutex stop_mutex_;  // the latch, and the agent's stop in the latch's order
  duo::common::StopLatch stop_latch_;
  std::vector<std::shared_ptr<void>> subscriptions_;
  std::unique_ptr<duo::services::ClockServer> clock_;
  std::mutex unknown_mutex_;
  std::string unknown_partner_state_;  // the last unknown partner state logged
  // Last: built after what it uses (the latch, the relay writer), destroyed before them.
  duo::common::RelayWorker relays_{[this] { publish_relay(); }};
};

void AgentNode::subscribe_plan_and_stop() {
  subscriptions_.push_back(node_.create_subscription<duo_msgs::msg::DuoPlan>(
      "/duo/plan", QosProfile::latched(1), [this](const duo_msgs::msg::DuoPlan& m) {
        try {
          const auto offer =
              loop_.offer_plan(ctl::app::to_agent_plan(m), wall_seconds(), Clock::now());
          if (offer.refusal_status) {
            publish_status(*offer.refusal_status);
          } else {
            duo::log::get("controller")->info("{}", offer.decision.reason);
          }
        } catch (const std::exception& e) {
          duo::log::get("controller")->error("plan {}: {}", m.plan_id(), e.what());
        }
      }));
  // Two readers feeding the one latch: the volatile one matches every writer (`ros2 topic pub`
  // too); the transient-local one hears, at start, the last word of every live holder.
  const auto on_stop = [this](const duo_msgs::msg::Stop& m) { this->on_stop(m); };
  subscriptions_.push_back(node_.create_subscription<duo_msgs::msg::Stop>(
      "/duo/stop", QosProfile::reliable(10), on_stop));
  subscriptions_.push_back(node_.create_subscription<duo_msgs::msg::Stop>(
      "/duo/stop", QosProfile::latched(10), on_stop));
}

//! A change of the latch goes to the agent (its status follows within a cycle: a change of
//! state is published at once) and out again as this agent's relay.
//! A change goes to the agent under the latch's lock (in the latch's order), and out again as
//! this agent's relay from a thread of its own (RelayWorker: not from this DDS callback).
void AgentNode::on_stop(const duo_msgs::msg::Stop& m) {
  {
    std::lock_guard lock(stop_mutex_);
    if (!stop_latch_.apply(duo::services::to_stop_command(m))) return;
    const auto from = duo::common::origin(*stop_latch_.deciding());
    auto log = duo::log::get("controller");
    if (stop_latch_.engaged()) {
      log->warn("{}: stop engaged by '{}': {}", name_, from.who, from.why);
    } else {
      log->info("{}: stop released by '{}': {}", name_, from.who, from.why);
    }
    loop_.on_stop(stop_latch_.engaged(), from.who, from.why, Clock::now());
  }
  relays_.changed();
}

void AgentNode::publish_relay() {
  std::optional<duo::common::StopCommand> relay;
  {
    std::lock_guard lock(stop_mutex_);
    relay = stop_latch_.relay();
  }
  if (relay) stop_relay_pub_->publish(duo::services::to_stop_message(*relay));
}

void AgentNode::subscribe_pose_and_velocity() {
  subscriptions_.push_back(node_.create_subscription<geometry_msgs::msg::PoseStamped>(
      "pose", QosProfile::sensor(), [this](const geometry_msgs::msg::PoseStamped& m) {
        loop_.on_pose(ctl::app::to_pose(m), duo::services::to_seconds(m.header().stamp()),
                      Clock::now());
      }));
  if (loop_.config().velocity.source == ctl::VelocitySource::kOdom) {
    subscriptions_.push_back(node_.create_subscription<nav_msgs::msg::Odometry>(
        "odom", QosProfile::sensor(), [this](const nav_msgs::msg::Odometry& m) {
          loop_.on_velocity(ctl::app::to_velocity(m), Clock::now());
        }));
    return;
  }
  subscriptions_.push_back(node_.create_subscription<sensor_msgs::msg::JointState>(
      "joint_states", QosProfile::sensor(), [this](const sensor_msgs::msg::JointState& m) {
        const auto v = ctl::app::to_velocity(m, robot_);
        // A sample without both wheels is ignored; the staleness check catches a lasting gap.
        if (v) loop_.on_velocity(*v, Clock::now());
      }));
}

void AgentNode::subscribe_partner() {
  subscriptions_.push_back(node_.create_subscription<duo_msgs::msg::ControllerStatus>(
      "/duo/" + loop_.config().partner_name() + "/controller_status", QosProfile::reliable(1),
      [this](const duo_msgs::msg::ControllerStatus& m) {
        const auto p = ctl::app::to_partner_status(m);
        if (!p.known) {
          std::lock_guard lock(unknown_mutex_);
          if (m.state() != unknown_partner_state_) {  // once per new string, not per message
            duo::log::get("controller")
                ->warn("partner {} reports an unknown state '{}': taken as stopped",
                       loop_.config().partner_name(), m.state());
            unknown_partner_state_ = m.state();
          }
        }
        loop_.on_partner_status(p.report, Clock::now());
      }));
}

//! The loop thread: a cycle per fresh pose or deadline, published; the watchdog kicked with
//! each status. Returns false when the loop failed (and asks for shutdown).
bool run_loop(ctl::ControlLoop& loop, AgentNode& node) {
  try {
    while (const auto cycle = loop.wait_and_step(wall_seconds)) {
      node.publish_torque(cycle->output, cycle->seq);
      if (cycle->status) {
        node.publish_status(*cycle->status);
        duo::app::notify_watchdog();
      }
    }
    return true;
  } catch (const std::exception& e) {
    duo::log::get("controller")->critical("control loop failed: {}", e.what());
    duo::app::request_shutdown();
    return false;
  }
}

//! SCHED_FIFO for the loop thread when the config asks for it; a refusal only warns.
void set_realtime_priority(std::thread& thread, int priority) {
  if (priority <= 0) return;
  sched_param param{};
  param.sched_priority = priority;
  const int rc = pthread_setschedparam(thread.native_handle(), SCHED_FIFO, &param);
  if (rc != 0) {
    duo::log::get("controller")
        ->warn(
            "controller.realtime_priority {}: SCHED_FIFO refused ({}); running with normal "
            "scheduling",
            priority, std::strerror(rc));
  }
}

int run_agent(const Options& options, const duo::app::CommonOptions& common, const CLI::App& app) {
  const ctl::AgentConfig config = load_config(options, common);
  const duo::RobotDescription robot = duo::load_robot_description(options.robot_description);
  duo::app::set_default_identity("controller-" + config.robot);
  if (duo::app::print_config(app, common,
                             duo::config::to_yaml(config) + duo::config::to_yaml(robot, "robot"))) {
    return duo::app::kExitOk;
  }
  duo::app::install_signal_handlers();
  ctl::ControlLoop loop(config, robot, Clock::now());  // validates: bad config -> exit 2
  AgentNode node(loop, robot, duo::app::resolve_domain(common.domain));

  std::atomic<bool> loop_ok{true};
  std::thread loop_thread([&] { loop_ok = run_loop(loop, node); });
  set_realtime_priority(loop_thread, config.controller.realtime_priority);
  auto log = duo::log::get("controller");
  log->info("{} agent up ({} controller, partner {}, domain {})", config.robot,
            ctl::to_string(config.controller.kind), config.partner_name(), node.domain_id());
  duo::app::notify_ready();
  while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
  }
  duo::app::notify_stopping();
  loop.stop();
  loop_thread.join();
  // Leave the wheels with a zero command, whatever the last cycle sent.
  node.publish_torque(ctl::AgentOutput{}, loop.next_seq());
  log->info("{} agent stopped", config.robot);
  return loop_ok ? duo::app::kExitOk : duo::app::kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TetherDuo controller agent: tracks one robot's share of the duo's plan",
               "duo-controller"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  Options options;
  duo::app::add_robot_description_option(app, options.robot_description);
  // Not CLI-required, so that --print-config works without it; the agent refuses to start
  // without it (exit 2).
  app.add_option("--robot", options.robot, "the robot this agent drives (left|right)");
  app.add_option("--controller", options.controller,
                 duo::config::enum_names<ctl::ControllerKind>() + " (default: the config's)")
      ->check(CLI::IsMember(controller_names()));
  app.add_option("--net-length", options.net_length,
                 "[m] the net this robot carries, reported for the mission's preflight "
                 "(default: the config's controller.net_length)");
  return duo::app::run(app, argc, argv, common, [&] { return run_agent(options, common, app); });
}
