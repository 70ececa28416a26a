#pragma once
// The physical parameters of one wheeled mobile robot (paper Table I) and where its pose
// point sits. Units: kg, kg m^2, m.

namespace duo::controller {

//! Rigid-body parameters of a differential-drive robot, as the dynamics of Eqs. 12-17 use them.
//! The pose q = (x, y, phi) is of a point P0 on the robot's centre line: `point_offset` ahead
//! of the wheel axle's midpoint; the centre of mass is `com_offset` ahead of P0.
//! The TurtleBot3 convention (the default, and what /duo/<robot>/pose reports) is P0 on the
//! axle (point_offset 0) with the CoM d = 0.02 m ahead. The geometry under which the paper's
//! Eqs. 13-14 are exact is point_offset = d, com_offset = -d (see docs/control.md).
struct RobotParams {
  double mass{1.43};           // m [kg]
  double inertia{0.146};       // J, about P0 [kg m^2]
  double half_track{0.144};    // R, half the wheel separation [m]
  double wheel_radius{0.033};  // r [m]
  double com_offset{0.02};     // CoM ahead of P0 [m]
  double point_offset{0.0};    // P0 ahead of the axle midpoint [m]

  //! Throws std::invalid_argument naming the first bad field.
  void validate() const;
  bool operator==(const RobotParams&) const = default;

  //! Table I with the TurtleBot3 pose convention (P0 on the axle, CoM d ahead).
  static RobotParams table_one() { return {}; }
  //! Table I in the geometry the paper's printed Eqs. 13-14 describe exactly.
  static RobotParams paper_geometry(double d = 0.02) {
    RobotParams p;
    p.com_offset = -d;
    p.point_offset = d;
    return p;
  }
};

}  // namespace duo::controller
