#include "monitor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <future>
#include <map>
#include <mutex>

#include "duo/common/log.hpp"
#include "duo/common/stop_latch.hpp"
#include "duo/services/clock_sync.hpp"
#include "duo/services/node.hpp"
#include "duo/services/planar_orientation.hpp"
#include "duo/services/stop_message.hpp"
#include "duo/services/time.hpp"
#include "status_intake.hpp"

namespace duo::cli::mission {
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

double steady_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct MissionMonitor::Impl {
  services::Node node;
  std::string who;
  mutable std::mutex mutex;
  mutable std::condition_variable changed;  // every status that arrives
  MonitorSnapshot view;
  std::array<std::deque<double>, 2> pose_times;  // the last second's receptions, per robot
  bool logging_poses{false};
  std::array<std::vector<PoseSample>, 2> poses;
  std::array<std::vector<duo::mission::EstimateSample>, 2> estimates;
  std::vector<core::Vec2> objects;
  std::vector<HeardStop> stops;
  std::shared_ptr<services::Publisher<duo_msgs::msg::DuoPlan>> plan_pub;
  std::shared_ptr<services::Publisher<duo_msgs::msg::MissionState>> mission_pub;
  std::shared_ptr<services::Publisher<duo_msgs::msg::Stop>> stop_pub;
  std::vector<std::shared_ptr<void>> subscriptions;

  Impl(int domain, const std::string& name) : node(name, "/duo", domain), who(name) {
    plan_pub = node.create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", QosProfile::latched(1));
    mission_pub =
        node.create_publisher<duo_msgs::msg::MissionState>("/duo/mission", QosProfile::latched(1));
    stop_pub = node.create_publisher<duo_msgs::msg::Stop>("/duo/stop", QosProfile::reliable(10));
    for (const bool left : {true, false}) subscribe_robot(left);
    subscriptions.push_back(node.create_subscription<duo_msgs::msg::ObjectStates>(
        "/duo/sim/objects", QosProfile::sensor(1), [this](const duo_msgs::msg::ObjectStates& m) {
          int in_net = 0;
          std::vector<core::Vec2> at;
          for (const auto& o : m.objects()) {
            in_net += o.in_net() ? 1 : 0;
            at.emplace_back(o.x(), o.y());
          }
          std::lock_guard lock(mutex);
          view.objects_total = static_cast<int>(m.objects().size());
          view.objects_in_net = in_net;
          view.objects_seen = true;
          objects = std::move(at);
        }));
    subscriptions.push_back(node.create_subscription<duo_msgs::msg::MissionState>(
        "/duo/mission", QosProfile::latched(1), [this](const duo_msgs::msg::MissionState& m) {
          MissionProgress p = mission_progress_of(m);
          std::lock_guard lock(mutex);
          view.mission = p;
          view.mission_heard = steady_now();
          changed.notify_all();
        }));
    subscriptions.push_back(node.create_subscription<duo_msgs::msg::Stop>(
        "/duo/stop", QosProfile::reliable(10), [this](const duo_msgs::msg::Stop& m) {
          // A holder's relay names the original sender: report that one (and not our own).
          const auto from = common::origin(services::to_stop_command(m));
          if (from.who == who) return;
          std::lock_guard lock(mutex);
          stops.push_back({from.who, from.why, m.engage(), steady_now()});
          if (stops.size() > 100) stops.erase(stops.begin());
          changed.notify_all();
        }));
  }

  void subscribe_robot(bool left) {
    const std::string robot = left ? "left" : "right";
    subscriptions.push_back(node.create_subscription<duo_msgs::msg::BridgeStatus>(
        robot + "/bridge_status", QosProfile::reliable(1),
        [this, left, robot](const duo_msgs::msg::BridgeStatus& m) {
          const double now = steady_now();
          std::lock_guard lock(mutex);
          take_bridge_status(m, robot, left ? view.left : view.right, now);
          changed.notify_all();  // a waiter looks once this lock is released
        }));
    subscriptions.push_back(node.create_subscription<duo_msgs::msg::ControllerStatus>(
        robot + "/controller_status", QosProfile::reliable(1),
        [this, left, robot](const duo_msgs::msg::ControllerStatus& m) {
          const double now = steady_now();
          std::lock_guard lock(mutex);
          RobotView& r = left ? view.left : view.right;
          take_controller_status(m, robot, r, now);
          view.highest_plan_id = std::max(view.highest_plan_id, r.plan_id);
          if (logging_poses) {
            estimates[left ? 0 : 1].push_back({m.plan_id(), m.plan_time(),
                                               m.payload_mass_estimate(), m.drag_force_estimate(),
                                               view.objects_seen ? view.objects_in_net : -1});
          }
          changed.notify_all();
        }));
    subscriptions.push_back(node.create_subscription<geometry_msgs::msg::PoseStamped>(
        robot + "/pose", QosProfile::sensor(1),
        [this, left](const geometry_msgs::msg::PoseStamped& m) {
          PoseSample p;
          p.stamp = services::to_seconds(m.header().stamp());
          p.x = m.pose().position().x();
          p.y = m.pose().position().y();
          p.phi = services::yaw_of(m.pose().orientation());
          const double now = steady_now();
          std::lock_guard lock(mutex);
          RobotView& r = left ? view.left : view.right;
          if (duo::mission::age(r.pose_heard, now) > 0.5) r.pose_since = now;  // a new stream
          r.pose = p;
          r.pose_heard = now;
          auto& times = pose_times[left ? 0 : 1];
          times.push_back(now);
          while (!times.empty() && times.front() < now - 1.0) times.pop_front();
          r.pose_rate_hz = static_cast<double>(times.size());  // poses in the last second
          if (logging_poses) poses[left ? 0 : 1].push_back(p);
        }));
  }
};

MissionMonitor::MissionMonitor(int domain, const std::string& name)
    : impl_(std::make_unique<Impl>(domain, name)) {}
MissionMonitor::~MissionMonitor() = default;

services::Node& MissionMonitor::node() { return impl_->node; }
const std::string& MissionMonitor::who() const { return impl_->who; }

MonitorSnapshot MissionMonitor::snapshot() const {
  std::lock_guard lock(impl_->mutex);
  MonitorSnapshot s = impl_->view;
  s.taken = steady_now();
  return s;
}

bool MissionMonitor::wait_until(const std::function<bool(const MonitorSnapshot&)>& ready,
                                std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(impl_->mutex);
  for (;;) {
    MonitorSnapshot s = impl_->view;
    s.taken = steady_now();
    if (ready(s)) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    // Ages grow without any message: look again at least every 50 ms.
    impl_->changed.wait_until(
        lock, std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
  }
}

void MissionMonitor::start_pose_log() {
  std::lock_guard lock(impl_->mutex);
  impl_->logging_poses = true;
  for (auto& p : impl_->poses) p.clear();
  for (auto& e : impl_->estimates) e.clear();
}

std::vector<duo::mission::EstimateSample> MissionMonitor::estimate_log(bool left) const {
  std::lock_guard lock(impl_->mutex);
  return impl_->estimates[left ? 0 : 1];
}

std::vector<PoseSample> MissionMonitor::pose_log(bool left) const {
  std::vector<PoseSample> out;
  {
    std::lock_guard lock(impl_->mutex);
    out = impl_->poses[left ? 0 : 1];
  }
  // Best effort delivery keeps order per writer, but sort anyway: the tracking needs it.
  std::stable_sort(out.begin(), out.end(),
                   [](const PoseSample& a, const PoseSample& b) { return a.stamp < b.stamp; });
  return out;
}

std::vector<core::Vec2> MissionMonitor::objects() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->objects;
}

std::optional<HeardStop> MissionMonitor::stop_heard_since(double since) const {
  std::lock_guard lock(impl_->mutex);
  for (const auto& s : impl_->stops) {
    if (s.engage && s.heard >= since) return s;
  }
  return std::nullopt;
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

void MissionMonitor::publish_mission(const MissionProgress& r) {
  duo_msgs::msg::MissionState m;
  m.stamp() = services::now_stamp();
  m.scenario(r.scenario);
  m.state(duo::mission::to_string(r.state));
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
  m.who(impl_->who);
  m.why(why);
  m.engage(true);
  impl_->stop_pub->publish(m);
}

std::vector<duo::mission::ClockReading> MissionMonitor::read_clocks(
    std::chrono::milliseconds timeout) {
  // Every agent that stamps what the plan's clock runs on: the controllers (the plan's start)
  // and the bridges (joint states and odometry). Asked at once, each with its own client.
  constexpr int kExchanges = 8;
  std::vector<std::pair<std::string, std::future<services::ClockEstimate>>> asked;
  for (const char* robot : {"left", "right"}) {
    for (const char* agent : {"controller", "bridge"}) {
      const std::string service = fmt::format("/duo/{}/{}/clock", robot, agent);
      asked.emplace_back(fmt::format("{}-{}", agent, robot),
                         std::async(std::launch::async, [this, service, timeout] {
                           return services::estimate_clock_offset(impl_->node, service, kExchanges,
                                                                  timeout);
                         }));
    }
  }
  std::vector<duo::mission::ClockReading> out;
  for (auto& [agent, estimate] : asked) {
    out.push_back(clock_reading_of(agent, estimate.get()));
  }
  return out;
}

}  // namespace duo::cli::mission
