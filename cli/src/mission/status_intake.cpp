#include "status_intake.hpp"

#include "duo/common/log.hpp"

namespace duo::cli::mission {
namespace {

duo::mission::LoopView loop_of(const duo_msgs::msg::LoopStats& m) {
  duo::mission::LoopView v;
  v.rate_hz = m.rate_hz();
  v.period_p50 = m.period_p50();
  v.period_p99 = m.period_p99();
  v.period_max = m.period_max();
  v.overruns = m.overruns();
  return v;
}

}  // namespace

void take_bridge_status(const duo_msgs::msg::BridgeStatus& m, const std::string& robot,
                        duo::mission::RobotView& r, double heard) {
  const auto state = hardware_bridge::parse_bridge_state(m.state());
  if (!state && m.state() != r.bridge_state_text) {
    log::get("mission")->warn("bridge-{} reports an unknown state '{}': taken as not running",
                              robot, m.state());
  }
  r.bridge_state = state;
  r.bridge_state_text = m.state();
  r.bridge_reason = m.reason();
  r.bridge_stop_engaged = m.stop_engaged();
  r.servos.clear();
  for (const auto& s : m.servos()) {
    duo::mission::ServoView v;
    v.id = s.id();
    v.joint = s.joint();
    v.temperature_c = s.temperature_c();
    v.voltage_v = s.voltage_v();
    v.current_a = s.current_a();
    v.hardware_error = s.hardware_error();
    v.alert = s.alert();
    r.servos.push_back(std::move(v));
  }
  r.bridge_cycle = loop_of(m.cycle());
  r.bus_errors = m.bus_errors();
  r.bus_retries = m.retries();
  r.bridge_heard = heard;
}

void take_controller_status(const duo_msgs::msg::ControllerStatus& m, const std::string& robot,
                            duo::mission::RobotView& r, double heard) {
  const auto state = controller::parse_agent_state(m.state());
  if (!state && m.state() != r.controller_state_text) {
    log::get("mission")->warn("controller-{} reports an unknown state '{}': taken as not ready",
                              robot, m.state());
  }
  r.controller_state = state;
  r.controller_state_text = m.state();
  r.controller_reason = m.reason();
  r.controller_law = m.controller();
  r.plan_id = m.plan_id();
  r.tracking_error = m.tracking_error();
  r.tracking_error_rms = m.tracking_error_rms();
  r.tracking_error_max = m.tracking_error_max();
  r.net_length = m.net_length();
  r.payload_mass_estimate = m.payload_mass_estimate();
  r.drag_force_estimate = m.drag_force_estimate();
  r.torque_saturated = m.saturated();
  r.controller_heard = heard;
}

void take_localizer_status(const duo_msgs::msg::LocalizerStatus& m, duo::mission::RobotView& r,
                           double heard) {
  r.localizer_state_text = m.state();
  r.localizer_reason = m.reason();
  r.match_quality = m.match_quality();
  r.beams_used = m.beams_used();
  r.scan_rate_hz = m.scan_rate_hz();
  r.localizer_heard = heard;
}

duo::mission::MissionProgress mission_progress_of(const duo_msgs::msg::MissionState& m) {
  const auto phase = duo::mission::parse_mission_phase(m.state());
  duo::mission::MissionProgress p;
  p.scenario = m.scenario();
  p.state = phase.value_or(duo::mission::MissionPhase::kFailed);
  p.message = phase ? m.message() : "unknown state '" + m.state() + "': " + m.message();
  p.plan_id = m.plan_id();
  p.elapsed = m.elapsed();
  p.progress = m.progress();
  p.objects_total = static_cast<int>(m.objects_total());
  p.objects_in_net = static_cast<int>(m.objects_in_net());
  return p;
}

duo::mission::ClockReading clock_reading_of(const std::string& agent,
                                            const services::ClockEstimate& e) {
  duo::mission::ClockReading r;
  r.agent = agent;
  if (e.ok()) {
    r.offset = std::chrono::duration<double>(e.offset).count();
    r.round_trip = std::chrono::duration<double>(e.round_trip).count();
  } else {
    r.error = e.error;
  }
  return r;
}

}  // namespace duo::cli::mission
