#pragma once
// The physical parameters of one wheeled mobile robot (paper Table I) as the dynamics use them,
// and where its pose point sits. Units: kg, kg m^2, m. The numbers come from the one robot
// description (duo::RobotDescription, --robot-description); nothing here restates them.

#include "duo/common/robot_description.hpp"

namespace duo::controller {

//! Rigid-body parameters of a differential-drive robot, as the dynamics of Eqs. 12-17 use them.
//! The pose q = (x, y, phi) is of a point P0 on the robot's centre line: `point_offset` ahead
//! of the wheel axle's midpoint; the centre of mass is `com_offset` ahead of P0.
//! The TurtleBot3 convention (table_one(), and what /duo/<robot>/pose reports) is P0 on the
//! axle (point_offset 0) with the CoM d = 0.02 m ahead. The geometry under which the paper's
//! Eqs. 13-14 are exact is point_offset = d, com_offset = -d (see docs/control.md).
//! A default-constructed RobotParams is all zeros and invalid: build it from a description.
struct RobotParams {
  double mass{0};          // m [kg]
  double inertia{0};       // J, about P0 [kg m^2]
  double half_track{0};    // R, half the wheel separation [m]
  double wheel_radius{0};  // r [m]
  double com_offset{0};    // CoM ahead of P0 [m]
  double point_offset{0};  // P0 ahead of the axle midpoint [m]

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("mass", mass, "kg", Rule::positive(), "m");
    a.field("inertia", inertia, "kg m^2", Rule::positive(), "J about P0");
    a.field("half_track", half_track, "m", Rule::positive(), "R, half the wheel separation");
    a.field("wheel_radius", wheel_radius, "m", Rule::positive(), "r");
    a.field("com_offset", com_offset, "m", {}, "centre of mass ahead of P0");
    a.field("point_offset", point_offset, "m", {}, "P0 ahead of the axle midpoint");
    // Mbar(1,1) = J + m a^2 + 2 m e a is the rotational inertia about the axle; it must be > 0
    // or the reduced model is not invertible.
    a.check(
        inertia + mass * point_offset * point_offset + 2.0 * mass * com_offset * point_offset > 0.0,
        "inertia",
        "is too small for the offsets: the inertia about the wheel axle (J + m a^2 + 2 m e a) "
        "must be positive");
  }
  //! Throws duo::config::ConfigError naming the first bad field (`robot.<field>`).
  void validate() const;
  bool operator==(const RobotParams&) const = default;

  //! The shipped TurtleBot3 Waffle Pi (RobotDescription{}) with P0 on the axle.
  static RobotParams table_one();
  //! Table I's body in the geometry the paper's printed Eqs. 13-14 describe exactly: P0 a
  //! look-ahead point d ahead of the axle, the CoM on the axle.
  static RobotParams paper_geometry(double d = 0.02) {
    RobotParams p = table_one();
    p.com_offset = -d;
    p.point_offset = d;
    return p;
  }
};

//! The controller's model of the robot described by `robot`, with the pose point P0
//! `point_offset` ahead of the axle midpoint (a modelling choice of the controller config).
//! The description gives the CoM offset d and the inertia about the axle; moved to P0 they are
//! e = d - a and J_P0 = J_axle - m d^2 + m e^2 (parallel axes through the CoM).
RobotParams robot_params(const duo::RobotDescription& robot, double point_offset = 0.0);

}  // namespace duo::controller
