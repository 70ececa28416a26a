#include "mission_monitor.hpp"

#include <array>
#include <condition_variable>
#include <cstddef>
#include <utility>

#include "duo/common/log.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"

namespace duo::cli::demo {
namespace {

using services::QosProfile;

std::vector<duo_msgs::msg::TrajectoryPoint> to_points(const core::Trajectory& in) {
  std::vector<duo_msgs::msg::TrajectoryPoint> out;
  out.reserve(in.size());
  for (const auto& p : in) {
    duo_msgs::msg::TrajectoryPoint m;
    m.t(p.t);
    m.x(p.x);
    m.y(p.y);
    m.phi(p.phi);
    out.push_back(m);
  }
  return out;
}

}  // namespace

const char* to_string(MissionPhase phase) { return enum_name(phase, "failed"); }

std::optional<MissionPhase> parse_mission_phase(std::string_view text) {
  return enum_from_name<MissionPhase>(text);
}

struct MissionMonitor::Impl {
  services::Node node;
  mutable std::mutex mutex;
  mutable std::condition_variable changed;  // every status that arrives
  MonitorSnapshot view;
  std::shared_ptr<services::Publisher<duo_msgs::msg::DuoPlan>> plan_pub;
  std::shared_ptr<services::Publisher<duo_msgs::msg::MissionState>> mission_pub;
  std::shared_ptr<services::Publisher<duo_msgs::msg::Stop>> stop_pub;
  std::vector<std::shared_ptr<void>> subscriptions;

  explicit Impl(int domain) : node("demo", "/duo", domain) {
    plan_pub = node.create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", QosProfile::latched(1));
    mission_pub =
        node.create_publisher<duo_msgs::msg::MissionState>("/duo/mission", QosProfile::latched(1));
    stop_pub = node.create_publisher<duo_msgs::msg::Stop>("/duo/stop", QosProfile::reliable(10));
    for (const bool left : {true, false}) {
      const std::string robot = left ? "left" : "right";
      subscriptions.push_back(node.create_subscription<duo_msgs::msg::BridgeStatus>(
          robot + "/bridge_status", QosProfile::reliable(1),
          [this, left](const duo_msgs::msg::BridgeStatus& m) {
            const auto state = hardware_bridge::parse_bridge_state(m.state());
            std::lock_guard lock(mutex);
            RobotView& r = left ? view.left : view.right;
            if (!state && m.state() != r.bridge_state_text) {
              log::get("demo")->warn(
                  "bridge-{} reports an unknown state '{}': taken as not "
                  "running",
                  left ? "left" : "right", m.state());
            }
            r.bridge_state = state;
            r.bridge_state_text = m.state();
            r.bridge_reason = m.reason();
            r.bridge_stop_engaged = m.stop_engaged();
            r.servo_current_a.clear();
            for (const auto& servo : m.servos()) r.servo_current_a.push_back(servo.current_a());
            changed.notify_all();  // a waiter looks once this lock is released
          }));
      subscriptions.push_back(node.create_subscription<duo_msgs::msg::ControllerStatus>(
          robot + "/controller_status", QosProfile::reliable(1),
          [this, left](const duo_msgs::msg::ControllerStatus& m) {
            const auto state = controller::parse_agent_state(m.state());
            std::lock_guard lock(mutex);
            RobotView& r = left ? view.left : view.right;
            if (!state && m.state() != r.controller_state_text) {
              log::get("demo")->warn(
                  "controller-{} reports an unknown state '{}': taken as not "
                  "ready",
                  left ? "left" : "right", m.state());
            }
            r.controller_state = state;
            r.controller_state_text = m.state();
            r.controller_reason = m.reason();
            r.plan_id = m.plan_id();
            r.tracking_error = m.tracking_error();
            r.tracking_error_rms = m.tracking_error_rms();
            r.tracking_error_max = m.tracking_error_max();
            changed.notify_all();
          }));
    }
    subscriptions.push_back(node.create_subscription<duo_msgs::msg::ObjectStates>(
        "/duo/sim/objects", QosProfile::sensor(1), [this](const duo_msgs::msg::ObjectStates& m) {
          int in_net = 0;
          for (const auto& o : m.objects()) in_net += o.in_net() ? 1 : 0;
          std::lock_guard lock(mutex);
          view.objects_total = static_cast<int>(m.objects().size());
          view.objects_in_net = in_net;
          view.objects_seen = true;
        }));
  }
};

MissionMonitor::MissionMonitor(int domain) : impl_(std::make_unique<Impl>(domain)) {}
MissionMonitor::~MissionMonitor() = default;

MonitorSnapshot MissionMonitor::snapshot() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->view;
}

bool MissionMonitor::wait_until(const std::function<bool(const MonitorSnapshot&)>& ready,
                                std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(impl_->mutex);
  return impl_->changed.wait_until(lock, deadline, [&] { return ready(impl_->view); });
}

void MissionMonitor::publish_plan(const core::Plan& plan, unsigned plan_id, double start_time) {
  duo_msgs::msg::DuoPlan m;
  m.header().stamp() = services::now_stamp();
  m.header().frame_id("map");
  m.plan_id(plan_id);
  m.scenario(plan.scenario);
  m.left_robot("left");
  m.right_robot("right");
  m.start_time() = services::stamp_from_seconds(start_time);
  m.step_time(plan.step_time);
  m.net_length(plan.net_length);
  m.d_min(plan.d_min);
  m.d_rest(plan.d_rest);
  m.left() = to_points(plan.left);
  m.right() = to_points(plan.right);
  impl_->plan_pub->publish(m);
}

void MissionMonitor::publish_mission(const MissionReport& r) {
  duo_msgs::msg::MissionState m;
  m.stamp() = services::now_stamp();
  m.scenario(r.scenario);
  m.state(to_string(r.state));
  m.message(r.message);
  m.plan_id(r.plan_id);
  m.elapsed(r.elapsed);
  m.progress(r.progress);
  m.objects_total(static_cast<uint32_t>(r.objects_total));
  m.objects_in_net(static_cast<uint32_t>(r.objects_in_net));
  impl_->mission_pub->publish(m);
}

void MissionMonitor::publish_stop(const std::string& why) {
  duo_msgs::msg::Stop m;
  m.stamp() = services::now_stamp();
  m.who("demo");
  m.why(why);
  m.engage(true);
  impl_->stop_pub->publish(m);
}

}  // namespace duo::cli::demo
