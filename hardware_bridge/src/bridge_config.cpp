#include "duo/hardware_bridge/bridge_config.hpp"

namespace duo::hardware_bridge {

BridgeConfig load_bridge_config(const std::string& file) {
  return duo::config::read_file<BridgeConfig>(file, "bridge");
}

WheelDriverConfig driver_config(const BridgeConfig& bridge, const RobotDescription& robot,
                                const std::string& where) {
  // The description's own rules first: they hold the IDs in range before the narrowing below.
  duo::config::validate(robot, where, "robot");
  WheelDriverConfig c;
  const WheelDescription* wheels[] = {&robot.left, &robot.right};
  for (std::size_t i = 0; i < 2; ++i) {
    c.wheels[i].id = static_cast<std::uint8_t>(wheels[i]->servo_id);
    c.wheels[i].joint = wheels[i]->joint;
    c.wheels[i].reverse = wheels[i]->reverse;
  }
  c.torque_constant = robot.torque_constant;
  c.max_current = robot.max_current;
  c.model_number = static_cast<std::uint16_t>(robot.servo_model_number);
  c.servos = bridge.servos;
  // The driver's keys are the description's, so its refusals name the robot file's key.
  duo::config::validate(c, where, "robot");
  return c;
}

OdometryConfig odometry_config(const RobotDescription& robot) {
  return {robot.wheel_radius, robot.wheel_separation};
}

}  // namespace duo::hardware_bridge
