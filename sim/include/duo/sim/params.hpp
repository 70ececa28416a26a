#pragma once
// Every physical constant of the simulator, with its source (docs/simulator.md has the table).
// Value types with defaults (the paper's Table I and the TurtleBot3 Waffle Pi) and validate().

#include <stdexcept>
#include <string>

namespace duo::config {
class Section;
}

namespace duo::sim {

//! One TurtleBot3 Waffle Pi. Body frame: origin at the wheel-axle midpoint (base_footprint),
//! x forward, y to the left.
struct RobotParams {
  double mass{1.43};               // m [kg], Table I
  double inertia{0.146};           // J about the axle midpoint [kg m^2], Table I (Eq. 13: M33)
  double wheel_radius{0.033};      // r [m], Table I
  double wheel_separation{0.288};  // 2R [m], Table I (R = 0.144; the URDF says 0.287)
  double com_offset{0.02};         // d [m], CoM ahead of the axle, Table I
  // Footprint rectangle in the body frame (TurtleBot3 Waffle Pi, 281 x 306 mm) [m].
  double footprint_back{-0.205};
  double footprint_front{0.077};
  double footprint_half_width{0.153};
  double traction_friction{1.0};   // mu of rubber on floor: longitudinal force limit mu*N
  double lateral_friction{1.0};    // mu of the lateral grip that keeps the no-side-slip rule
  double rolling_resistance{0.03}; // C_rr: drag C_rr*N per wheel (tyre, casters, gearbox)
  double body_friction{0.5};       // contact friction of the body against walls and objects
  void validate() const;
};

//! The net: a chain of cuboid links between the backs of the two robots (Table I).
struct NetParams {
  double link_length{0.1};     // nominal [m]; the count is round(length / link_length)
  double link_width{0.01};     // [m] top-down thickness (Table I: 1 x 10 x 8 cm)
  double link_mass{0.002};     // [kg]
  double joint_damping{1e-3};  // viscous torque per relative rate [N m s/rad]
  double floor_friction{0.2};  // mu1 = mu2 = 0.2 of Table I, against the floor and objects
  void validate() const;
};

//! The objects: cubes (size and mass per object come from the scenario).
struct ObjectParams {
  double default_mass{0.025};  // [kg], Table I
  double floor_friction{0.5};  // cardboard/wood on a lab floor (the paper gives none)
  double contact_friction{0.5};
  void validate() const;
};

struct SimParams {
  double step{0.001};         // fixed physics step [s] (1 kHz)
  double gravity{9.81};       // only for the normal loads of floor friction [m/s^2]
  int velocity_iterations{8};
  int position_iterations{3};
  double wall_thickness{0.5};  // of the closed border outside the map [m]
  RobotParams robot;
  NetParams net;
  ObjectParams objects;
  //! Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

//! Reads the `physics` keys of deploy/config/duo-sim.yaml onto `params` (unknown keys are
//! errors, through config::Section) and validates the result.
void read_params(config::Section& section, SimParams& params);

}  // namespace duo::sim
