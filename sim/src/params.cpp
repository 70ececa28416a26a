#include "duo/sim/params.hpp"

namespace duo::sim {

SimRobot make_sim_robot(const RobotDescription& d, const RobotParams& tyres) {
  config::validate(d, "robot description", "robot");
  config::validate(tyres, "sim config", "physics.robot");
  SimRobot r;
  r.mass = d.mass;
  r.inertia = d.inertia;
  r.com_offset = d.com_offset;
  r.wheel_radius = d.wheel_radius;
  r.wheel_separation = d.wheel_separation;
  r.footprint_back = d.footprint_back;
  r.footprint_front = d.footprint_front;
  r.footprint_half_width = d.footprint_half_width;
  r.traction_friction = tyres.traction_friction;
  r.lateral_friction = tyres.lateral_friction;
  r.rolling_resistance = tyres.rolling_resistance;
  r.body_friction = tyres.body_friction;
  // A wheel mounted mirrored (its Drive Mode reverse bit) turns its shaft clockwise, seen from
  // the horn, when rolling forward: the simulator mounts it so and the bridge undoes it.
  const auto servo = [](const WheelDescription& w) {
    return WheelServo{static_cast<std::uint8_t>(w.servo_id), w.reverse ? -1 : +1};
  };
  r.left = servo(d.left);
  r.right = servo(d.right);
  r.torque_constant = d.torque_constant;
  return r;
}

}  // namespace duo::sim
