#include "bridge_messages.hpp"

#include <cmath>

#include "duo/services/planar_orientation.hpp"
#include "duo/services/time.hpp"

namespace duo::hardware_bridge::app {

sensor_msgs::msg::JointState to_joint_state(const BridgeSample& sample,
                                            const WheelDriverConfig& driver) {
  sensor_msgs::msg::JointState m;
  m.header().stamp() = duo::services::now_stamp();
  for (std::size_t i = 0; i < 2; ++i) {
    m.name().push_back(driver.wheels[i].joint);
    m.position().push_back(sample.wheels[i].angle);
    m.velocity().push_back(sample.wheels[i].velocity);
    m.effort().push_back(sample.wheels[i].torque);
  }
  return m;
}

nav_msgs::msg::Odometry to_odometry(const BridgeSample& sample, const BridgeConfig& config) {
  nav_msgs::msg::Odometry m;
  m.header().stamp() = duo::services::now_stamp();
  m.header().frame_id(config.robot + "/odom");
  m.child_frame_id(config.robot + "/base_footprint");
  const auto& o = sample.odometry;
  m.pose().pose().position().x(o.x);
  m.pose().pose().position().y(o.y);
  m.pose().pose().orientation() = duo::services::orientation_of_yaw(o.theta);
  m.twist().twist().linear().x(o.linear);
  m.twist().twist().angular().z(o.angular);
  return m;
}

duo_msgs::msg::BridgeStatus to_bridge_status(const BridgeStatusSnapshot& s,
                                             const duo::common::LoopStats& loop,
                                             const Bridge& bridge) {
  const auto& config = bridge.config();
  const auto& wheels = bridge.driver_config().wheels;
  duo_msgs::msg::BridgeStatus m;
  m.stamp() = duo::services::now_stamp();
  m.robot(config.robot);
  m.state(to_string(s.state));
  m.reason(s.reason);
  m.port(config.port);
  m.cycle().rate_hz(loop.rate_hz);
  m.cycle().period_mean(loop.period_mean);
  m.cycle().period_p50(loop.period_p50);
  m.cycle().period_p99(loop.period_p99);
  m.cycle().period_max(loop.period_max);
  m.cycle().cycles(loop.cycles);
  m.cycle().overruns(loop.overruns);
  m.bus_errors(s.counters.bus_errors);
  m.retries(s.counters.retries);
  m.watchdog_trips(s.counters.watchdog_trips);
  m.reconnects(s.counters.reconnects);
  m.stop_engaged(s.stop_engaged);
  m.fast_sync_read(s.fast_sync_read);
  m.bytes_per_cycle(s.bytes_per_cycle);
  for (std::size_t i = 0; i < 2; ++i) {
    duo_msgs::msg::ServoStatus servo;
    servo.id(wheels[i].id);
    servo.joint(wheels[i].joint);
    servo.temperature_c(s.servos[i].temperature);
    servo.voltage_v(s.servos[i].voltage);
    servo.current_a(s.current[i]);
    servo.hardware_error(s.servos[i].hardware_error);
    servo.alert(s.alert[i]);
    m.servos().push_back(servo);
  }
  return m;
}

}  // namespace duo::hardware_bridge::app
