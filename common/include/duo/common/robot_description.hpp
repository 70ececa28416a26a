#pragma once
// The one description of the robot that every program reads: the bridge (servos, wheels,
// odometry), the controller (the dynamics of Eqs. 12-17), the simulator (body and footprint),
// the planner (its radius) and the localiser (the scanner's mounting pose). A deployment with
// another robot changes one file: /etc/duo/robot.yaml (deploy/config/robot.yaml in the tree),
// given to each program as --robot-description FILE (docs/robot.md).
//
// The defaults are the TurtleBot3 Waffle Pi of the paper's lab, each with its source. Frame:
// base_footprint, the wheel-axle midpoint on the floor, x forward, y to the left.

#include <cstdint>
#include <filesystem>
#include <string>

#include "duo/common/config/fields.hpp"

namespace duo {

//! One wheel: its servo and the joint name it is published under.
struct WheelDescription {
  int servo_id{1};
  std::string joint{"left_wheel"};
  //! Drive Mode bit 0: the wheel mounted mirrored (the right one), so + drives forward.
  bool reverse{false};

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("servo_id", servo_id, "", Rule::in(0, 252), "Dynamixel ID on the bus");
    a.field("joint", joint, "", Rule::non_empty(), "name in joint_states");
    a.field("reverse", reverse, "", {}, "mounted mirrored: Drive Mode bit 0");
  }
  bool operator==(const WheelDescription&) const = default;
};

//! Where a sensor sits on the robot, in base_footprint [m, m, rad].
struct MountPose {
  double x{0}, y{0}, yaw{0};

  template <typename Archive>
  void describe(Archive& a) {
    a.field("x", x, "m", {}, "ahead of the axle midpoint");
    a.field("y", y, "m", {}, "to the left");
    a.field("yaw", yaw, "rad", config::Rule::in(-3.141592653589793, 3.141592653589793),
            "counter-clockwise from the robot's heading");
  }
  bool operator==(const MountPose&) const = default;
};

struct RobotDescription {
  std::string model{"turtlebot3_waffle_pi"};

  // Body. Paper Table I (m, J, d); footprint and radius from the TurtleBot3 Waffle Pi.
  double mass{1.43};                   // m [kg], Table I
  double inertia{0.146};               // J about the axle midpoint [kg m^2], Table I
  double com_offset{0.02};             // d [m], centre of mass ahead of the axle midpoint, Table I
  double footprint_back{-0.205};       // [m] rear edge; Waffle Pi 281 x 306 mm
  double footprint_front{0.077};       // [m] front edge
  double footprint_half_width{0.153};  // [m]
  double radius{0.21};  // [m] circumscribed radius the planner keeps clear (scenario.md)

  // Wheels. The radius is Table I's r and the TurtleBot3 spec; the separation is the
  // TurtleBot3's own 0.287 m (URDF, OpenCR firmware): Table I's R = 0.144 m rounds it.
  double wheel_radius{0.033};      // r [m]
  double wheel_separation{0.287};  // 2R [m], between the wheels' contact points
  WheelDescription left{1, "left_wheel", false};
  WheelDescription right{2, "right_wheel", true};

  // Servos: Dynamixel XM430-W210-T (e-Manual: 3.0 N m stall torque, 2.3 A stall current at
  // 12 V).
  int servo_model_number{1030};
  double torque_constant{3.0 / 2.3};  // [N m/A], stall torque over stall current
  double max_current{2.3};            // [A] the bridge never commands more
  double torque_limit{1.5};           // [N m] per wheel the controller commands at most

  // The LDS-01 laser scanner: base_scan in the Waffle Pi URDF (scan_joint, -0.064 m behind
  // the axle; 0.122 m up, which a planar scanner does not need).
  MountPose scanner{-0.064, 0.0, 0.0};

  double half_track() const { return wheel_separation / 2.0; }
  //! The wheel torque at `max_current` [N m].
  double max_wheel_torque() const { return torque_constant * max_current; }

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("model", model, "", Rule::non_empty(), "what this describes");
    a.field("mass", mass, "kg", Rule::positive(), "m, paper Table I");
    a.field("inertia", inertia, "kg m^2", Rule::positive(),
            "J about the axle midpoint, paper Table I");
    a.field("com_offset", com_offset, "m", {}, "d: centre of mass ahead of the axle midpoint");
    a.field("footprint_back", footprint_back, "m", Rule::above_up_to(-2, 0),
            "rear edge of the body (negative: behind the axle)");
    a.field("footprint_front", footprint_front, "m", Rule::above_up_to(0, 2),
            "front edge of the body");
    a.field("footprint_half_width", footprint_half_width, "m", Rule::above_up_to(0, 2),
            "half the body's width");
    a.field("radius", radius, "m", Rule::above_up_to(0, 5),
            "circumscribed radius the planner keeps clear of obstacles");
    a.field("wheel_radius", wheel_radius, "m", Rule::above_up_to(0, 1), "r");
    a.field("wheel_separation", wheel_separation, "m", Rule::above_up_to(0, 5),
            "2R, between the wheels' contact points");
    a.section("left", left, "the left wheel");
    a.section("right", right, "the right wheel");
    a.field("servo_model_number", servo_model_number, "", Rule::in(0, 65535),
            "Dynamixel model number the bridge expects (1030: XM430-W210)");
    a.field("torque_constant", torque_constant, "N m/A", Rule::positive(),
            "wheel torque per ampere");
    a.field("max_current", max_current, "A", Rule::above_up_to(0, 10),
            "most current the bridge commands");
    a.field("torque_limit", torque_limit, "N m", Rule::positive(),
            "most torque the controller commands per wheel");
    a.section("scanner", scanner, "the laser scanner's mount in base_footprint");
    a.check(inertia > mass * com_offset * com_offset, "inertia",
            "must exceed mass * com_offset^2 (it is about the axle, not the centre of mass)");
    a.check(wheel_separation / 2 <= footprint_half_width, "wheel_separation",
            "must fit inside the footprint (at most 2 * footprint_half_width)");
    a.check(left.servo_id != right.servo_id, "right.servo_id", "must differ from left.servo_id");
    a.check(left.joint != right.joint, "right.joint", "must differ from left.joint");
    a.check(torque_limit <= max_wheel_torque() + 1e-9, "torque_limit",
            "must be at most torque_constant * max_current (" +
                config::format_number(max_wheel_torque()) + " N m)");
  }

  bool operator==(const RobotDescription&) const = default;
};

//! Reads the `robot:` section of a robot description file; an empty path gives the shipped
//! TurtleBot3 Waffle Pi. Throws config::ConfigError naming the file and the key.
RobotDescription load_robot_description(const std::filesystem::path& file);

}  // namespace duo
