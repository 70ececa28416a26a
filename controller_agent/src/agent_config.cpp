#include "duo/controller/agent_config.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace duo::controller {

namespace {
void require_positive(double v, const std::string& name) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(name + " must be > 0, got " + std::to_string(v));
  }
}

void read_vec2(duo::config::Section& s, const std::string& key, Vec2& value) {
  if (!s.has(key)) {
    s.read(key, value.x());  // marks the key as read; absent keeps the default
    return;
  }
  std::vector<double> v;
  s.read(key, v);
  if (v.size() != 2) s.fail(key, "must be a list of 2 numbers [nu channel, omega channel]");
  for (double x : v) {
    if (!std::isfinite(x)) s.fail(key, "must be finite");
  }
  value = {v[0], v[1]};
}
}  // namespace

void SafetyConfig::validate() const {
  require_positive(pose_timeout, "safety.pose_timeout");
  require_positive(velocity_timeout, "safety.velocity_timeout");
  require_positive(partner_timeout, "safety.partner_timeout");
  require_positive(tracking_error_max, "safety.tracking_error_max");
  require_positive(max_start_delay, "safety.max_start_delay");
  require_positive(clock_jump, "safety.clock_jump");
  if (!std::isfinite(hold_time) || hold_time < 0.0) {
    throw std::invalid_argument("safety.hold_time must be >= 0");
  }
}

std::string AgentConfig::partner_name() const {
  if (!partner.empty()) return partner;
  if (robot == "left") return "right";
  if (robot == "right") return "left";
  throw std::invalid_argument("controller.partner must be set for robot '" + robot +
                              "' (only left and right have a default partner)");
}

void AgentConfig::validate() const {
  if (robot.empty()) throw std::invalid_argument("--robot is required");
  if (partner_name() == robot) {
    throw std::invalid_argument("controller.partner must differ from the robot ('" + robot + "')");
  }
  if (controller != "mrac" && controller != "model") {
    throw std::invalid_argument("--controller must be mrac or model, got '" + controller + "'");
  }
  require_positive(rate_hz, "controller.rate_hz");
  require_positive(status_rate_hz, "controller.status_rate_hz");
  if (realtime_priority < 0 || realtime_priority > 99) {
    throw std::invalid_argument("controller.realtime_priority must be 0 (off) or 1-99, got " +
                                std::to_string(realtime_priority));
  }
  if (velocity_source != "odom" && velocity_source != "joint_states") {
    throw std::invalid_argument("velocity.source must be odom or joint_states, got '" +
                                velocity_source + "'");
  }
  if (left_joint.empty() || right_joint.empty() || left_joint == right_joint) {
    throw std::invalid_argument("velocity.left_joint and velocity.right_joint must be two names");
  }
  safety.validate();
  model_based.validate();
  mrac.validate();
}

AgentConfig load_agent_config(duo::config::Section root, AgentConfig c) {
  auto controller = root.section("controller");
  controller.read("kind", c.controller);
  controller.read("partner", c.partner);
  controller.read("require_partner", c.require_partner);
  controller.read("rate_hz", c.rate_hz);
  controller.read("status_rate_hz", c.status_rate_hz);
  controller.read("realtime_priority", c.realtime_priority);
  controller.finish();

  RobotParams robot = c.mrac.model;
  auto r = root.section("robot");
  r.read("mass", robot.mass);
  r.read("inertia", robot.inertia);
  r.read("half_track", robot.half_track);
  r.read("wheel_radius", robot.wheel_radius);
  r.read("com_offset", robot.com_offset);
  r.read("point_offset", robot.point_offset);
  r.finish();

  TrackingGains gains = c.mrac.gains;
  auto t = root.section("tracking");
  t.read("k1", gains.k1);
  t.read("k2", gains.k2);
  t.read("k3", gains.k3);
  t.finish();

  double torque_limit = c.mrac.torque_limit;
  auto limits = root.section("limits");
  limits.read("torque", torque_limit);
  limits.finish();

  auto m = root.section("mrac");
  read_vec2(m, "k", c.mrac.k);
  read_vec2(m, "q", c.mrac.q);
  read_vec2(m, "gamma_x", c.mrac.gamma_x);
  read_vec2(m, "gamma_m", c.mrac.gamma_m);
  read_vec2(m, "gamma_b", c.mrac.gamma_b);
  m.read("bound_x", c.mrac.bound_x);
  m.read("bound_m", c.mrac.bound_m);
  m.read("bound_b", c.mrac.bound_b);
  m.read("sigma", c.mrac.sigma);
  m.finish();

  auto mb = root.section("model");
  read_vec2(mb, "velocity_feedback", c.model_based.velocity_feedback);
  mb.finish();

  auto s = root.section("safety");
  s.read("pose_timeout", c.safety.pose_timeout);
  s.read("velocity_timeout", c.safety.velocity_timeout);
  s.read("partner_timeout", c.safety.partner_timeout);
  s.read("tracking_error_max", c.safety.tracking_error_max);
  s.read("max_start_delay", c.safety.max_start_delay);
  s.read("clock_jump", c.safety.clock_jump);
  s.read("hold_time", c.safety.hold_time);
  s.finish();

  auto v = root.section("velocity");
  v.read("source", c.velocity_source);
  v.read("left_joint", c.left_joint);
  v.read("right_joint", c.right_joint);
  v.finish();
  root.finish();

  c.mrac.model = c.model_based.model = robot;
  c.mrac.gains = c.model_based.gains = gains;
  c.mrac.torque_limit = c.model_based.torque_limit = torque_limit;
  return c;
}

}  // namespace duo::controller
