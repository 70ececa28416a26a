#include "duo/controller/robot_params.hpp"

namespace duo::controller {

void RobotParams::validate() const { duo::config::validate(*this, "robot model", "robot"); }

RobotParams RobotParams::table_one() { return robot_params(duo::RobotDescription{}); }

RobotParams robot_params(const duo::RobotDescription& robot, double point_offset) {
  RobotParams p;
  p.mass = robot.mass;
  p.half_track = robot.half_track();
  p.wheel_radius = robot.wheel_radius;
  p.point_offset = point_offset;
  p.com_offset = robot.com_offset - point_offset;
  p.inertia = robot.inertia - robot.mass * robot.com_offset * robot.com_offset +
              robot.mass * p.com_offset * p.com_offset;
  return p;
}

}  // namespace duo::controller
