#include "messages.hpp"

#include <cmath>

#include "duo/common/input.hpp"
#include "duo/services/planar_orientation.hpp"
#include "duo/services/time.hpp"

namespace duo::controller::app {

namespace {
std::vector<PlanPoint> to_points(const std::vector<duo_msgs::msg::TrajectoryPoint>& in) {
  std::vector<PlanPoint> out;
  out.reserve(in.size());
  for (const auto& p : in) out.push_back({p.t(), p.x(), p.y(), p.phi()});
  return out;
}
}  // namespace

AgentPlan to_agent_plan(const duo_msgs::msg::DuoPlan& m) {
  AgentPlan p;
  p.plan_id = m.plan_id();
  p.left_robot = m.left_robot();
  p.right_robot = m.right_robot();
  p.start_time = duo::services::to_seconds(m.start_time());
  p.left = to_points(m.left());
  p.right = to_points(m.right());
  return p;
}

Vec3 to_pose(const geometry_msgs::msg::PoseStamped& m) {
  return {m.pose().position().x(), m.pose().position().y(),
          duo::services::yaw_of(m.pose().orientation())};
}

Vec2 to_velocity(const nav_msgs::msg::Odometry& m) {
  return {m.twist().twist().linear().x(), m.twist().twist().angular().z()};
}

std::optional<Vec2> to_velocity(const sensor_msgs::msg::JointState& m,
                                const duo::RobotDescription& robot) {
  std::optional<double> wl, wr;
  for (std::size_t i = 0; i < m.name().size() && i < m.velocity().size(); ++i) {
    if (m.name()[i] == robot.left.joint) wl = m.velocity()[i];
    if (m.name()[i] == robot.right.joint) wr = m.velocity()[i];
  }
  if (!wl || !wr) return std::nullopt;
  const double r = robot.wheel_radius;
  return Vec2{0.5 * r * (*wr + *wl), r * (*wr - *wl) / (2.0 * robot.half_track())};
}

PartnerStatus to_partner_status(const duo_msgs::msg::ControllerStatus& m) {
  if (const auto state = parse_agent_state(m.state())) {
    return {{*state, m.plan_id(), m.reason()}, true};
  }
  return {{AgentState::kStopped, m.plan_id(),
           "unknown state '" + m.state() + "'" + (m.reason().empty() ? "" : ": " + m.reason())},
          false};
}

duo_msgs::msg::ControllerStatus to_message(const AgentStatus& s, const std::string& robot,
                                           const duo::common::LoopStats& loop) {
  duo_msgs::msg::ControllerStatus m;
  m.stamp() = duo::services::now_stamp();
  m.robot(robot);
  m.state(to_string(s.state));
  // Cut to what the bounded type has room for (a reason may quote the partner's): a status
  // too long to serialise would not be sent, and the partner would take us for silent.
  m.reason(duo::input::printable(s.reason, kMaxReasonChars));
  m.controller(s.controller);
  m.plan_id(s.plan_id);
  m.net_length(s.net_length);
  m.plan_time(s.plan_time);
  m.tracking_error(s.tracking_error);
  m.tracking_error_rms(s.tracking_error_rms);
  m.tracking_error_max(s.tracking_error_max);
  m.heading_error(s.heading_error);
  m.torque_left(s.torque.left);
  m.torque_right(s.torque.right);
  m.saturated(s.saturated);
  m.loop().rate_hz(loop.rate_hz);
  m.loop().period_mean(loop.period_mean);
  m.loop().period_p50(loop.period_p50);
  m.loop().period_p99(loop.period_p99);
  m.loop().period_max(loop.period_max);
  m.loop().cycles(loop.cycles);
  m.loop().overruns(loop.overruns);
  if (s.adaptive) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        m.delta_x().push_back(s.adaptive->delta_x(i, j));
        m.delta_m().push_back(s.adaptive->delta_m(i, j));
      }
    }
    m.payload_mass_estimate(s.adaptive->payload_mass);
    m.drag_force_estimate(s.adaptive->drag_force);
  }
  return m;
}

}  // namespace duo::controller::app
