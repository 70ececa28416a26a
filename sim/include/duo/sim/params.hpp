#pragma once
// The simulator's own constants, with their sources (docs/simulator.md has the table): what
// only a simulation needs (tyre and floor friction, the net, the objects, the step, the
// solver). The robot's body, wheels and servos are the robot description's
// (duo::RobotDescription); make_sim_robot is the one place the two meet.
//
// Each struct lists its fields once (describe); the config library reads, validates and
// prints them from that list.

#include <cstdint>

#include "duo/common/config/fields.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/localizer/lds01_protocol.hpp"

namespace duo::sim {

//! How the simulated tyres and body meet the floor and the world (the paper gives none).
struct RobotParams {
  double traction_friction{1.0};    // mu of rubber on floor: longitudinal force limit mu*N
  double lateral_friction{1.0};     // mu of the lateral grip that keeps the no-side-slip rule
  double rolling_resistance{0.03};  // C_rr: drag C_rr*N per wheel (tyre, casters, gearbox)
  double body_friction{0.5};        // contact friction of the body against walls and objects

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("traction_friction", traction_friction, "", Rule::non_negative(),
            "tyre grip along the heading (force limit mu * load)");
    a.field("lateral_friction", lateral_friction, "", Rule::non_negative(),
            "tyre grip sideways (the no-side-slip constraint)");
    a.field("rolling_resistance", rolling_resistance, "", Rule::non_negative(),
            "C_rr per wheel: tyre, casters and gearbox drag");
    a.field("body_friction", body_friction, "", Rule::non_negative(),
            "body against walls and objects");
  }
};

//! The net: a chain of cuboid links between the backs of the two robots (Table I).
struct NetParams {
  double link_length{0.1};     // nominal [m]; the count is round(length / link_length)
  double link_width{0.01};     // [m] top-down thickness (Table I: 1 x 10 x 8 cm)
  double link_mass{0.002};     // [kg]
  double joint_damping{1e-3};  // viscous torque per relative rate [N m s/rad]
  double floor_friction{0.2};  // mu1 = mu2 = 0.2 of Table I, against the floor and objects

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("link_length", link_length, "m", Rule::in(0.01, 1),
            "nominal; the count is round(length / link_length)");
    a.field("link_width", link_width, "m", Rule::positive(), "top-down thickness, Table I");
    a.field("link_mass", link_mass, "kg", Rule::positive(), "Table I");
    a.field("joint_damping", joint_damping, "N m s/rad", Rule::non_negative(), "Table I");
    a.field("floor_friction", floor_friction, "", Rule::non_negative(),
            "mu1 = mu2 of Table I, against the floor and objects");
  }
};

//! The objects: cubes (size and mass per object come from the scenario).
struct ObjectParams {
  double default_mass{0.025};  // [kg], Table I
  double floor_friction{0.5};  // cardboard/wood on a lab floor (the paper gives none)
  double contact_friction{0.5};

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("default_mass", default_mass, "kg", Rule::positive(),
            "when the scenario gives none, Table I");
    a.field("floor_friction", floor_friction, "", Rule::non_negative(),
            "cardboard or wood on a lab floor");
    a.field("contact_friction", contact_friction, "", Rule::non_negative(),
            "against the net, the robots and each other");
  }
};

struct SimParams {
  double step{0.001};    // fixed physics step [s] (1 kHz)
  double gravity{9.81};  // only for the normal loads of floor friction [m/s^2]
  int velocity_iterations{8};
  int position_iterations{3};
  double wall_thickness{0.5};  // of the closed border outside the map [m]
  RobotParams robot;
  NetParams net;
  ObjectParams objects;

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    // Above 10 ms the light net links (2 g) no longer hold together.
    a.field("step", step, "s", Rule::above_up_to(0, 0.01), "fixed physics step");
    a.field("gravity", gravity, "m/s^2", Rule::positive(), "for the floor's normal loads");
    a.field("velocity_iterations", velocity_iterations, "", Rule::at_least(1),
            "Box2D solver iterations per step");
    a.field("position_iterations", position_iterations, "", Rule::at_least(1),
            "Box2D position iterations per step");
    a.field("wall_thickness", wall_thickness, "m", Rule::positive(),
            "the closed border outside the map");
    a.section("robot", robot, "tyres and body surface (the body is the robot description's)");
    a.section("net", net, "Table I");
    a.section("objects", objects, "the cubes to gather");
  }
};

//! What the program publishes and traces, in Hz of simulated time.
struct OutputRates {
  double pose{100.0};    // /duo/<robot>/pose
  double objects{10.0};  // /duo/sim/objects
  double trace{50.0};    // --trace FILE

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("pose", pose, "Hz", Rule::positive(), "/duo/<robot>/pose");
    a.field("objects", objects, "Hz", Rule::positive(), "/duo/sim/objects");
    a.field("trace", trace, "Hz", Rule::positive(), "--trace FILE");
  }
};

//! SCHED_FIFO priorities of the simulator's threads (`threads:`), 0 for normal scheduling. The
//! emulated servos must answer as punctually as real ones on a loaded machine: the bridge gives
//! up on a cycle after a few hundred microseconds and reopens the port after 25 missed cycles
//! (50 ms), and its own cycle runs at 40. A refusal (no CAP_SYS_NICE, RLIMIT_RTPRIO 0) is
//! warned once and the run goes on with normal scheduling.
struct ThreadPriorities {
  int servos{45};   // each robot's serving thread: above the bridge's cycle, as hardware is
  int physics{30};  // the paced physics loop (not at --speed max, which would spin at it)

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("servos", servos, "", Rule::in(0, 99),
            "SCHED_FIFO priority of the emulated servos' answering threads (0: normal)");
    a.field("physics", physics, "", Rule::in(0, 99),
            "SCHED_FIFO priority of the paced physics loop (0: normal; never at --speed max)");
  }
};

//! The simulated LDS-01 of each robot (`lidar:`, docs/simulator.md "The laser scanners"): an
//! emulated scanner on a pty, its readings ray-cast at their own instants.
struct LidarParams {
  bool enabled{true};
  double rpm{300.0};         // a revolution every 60/rpm s: 5 Hz, as the real one turns
  double range_noise{0.01};  // [m] standard deviation of the Gaussian noise on each range
  double dropout{0.0};       // probability that a reading is no return
  std::uint32_t seed{1};     // of the noise and the dropouts: a run is repeatable

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("enabled", enabled, "", {},
            "an emulated LDS-01 per robot on a pty (<pty-dir>/<robot>-lidar)");
    a.field("rpm", rpm, "rpm", Rule::in(localizer::lds01::kMinRpm, localizer::lds01::kMaxRpm),
            "motor speed: a revolution every 60/rpm s (what the decoder accepts)");
    a.field("range_noise", range_noise, "m", Rule::in(0, 1),
            "standard deviation of the Gaussian noise on each range");
    a.field("dropout", dropout, "", Rule::in(0, 1), "probability that a reading is no return");
    a.field("seed", seed, "", {}, "of the noise and the dropouts (a run is repeatable)");
  }
};

//! duo-sim's config file (deploy/config/duo-sim.yaml): `physics:`, `rates:`, `threads:` and
//! `lidar:`.
struct SimConfig {
  SimParams physics;
  OutputRates rates;
  ThreadPriorities threads;
  LidarParams lidar;

  template <typename Archive>
  void describe(Archive& a) {
    a.section("physics", physics, "the simulation's own constants (docs/simulator.md)");
    a.section("rates", rates, "Hz of simulated time");
    a.section("threads", threads, "real-time priorities of the servo and physics threads");
    a.section("lidar", lidar, "each robot's simulated LDS-01 laser scanner");
    // An output happens on a step: none can be faster than the physics.
    const std::string at_most =
        "must be at most 1 / physics.step (" + config::format_number(1.0 / physics.step) + " Hz)";
    const double fastest = 1.0 / physics.step * (1.0 + 1e-9);
    a.check(rates.pose <= fastest, "rates.pose", at_most);
    a.check(rates.objects <= fastest, "rates.objects", at_most);
    a.check(rates.trace <= fastest, "rates.trace", at_most);
  }
};

//! How a wheel's servo is mounted: its ID and the sign from the wheel's forward rotation to the
//! shaft's counter-clockwise rotation seen from the horn. On a TurtleBot3 both horns face
//! outwards, so the left shaft turns CCW when rolling forward (+1), the right one CW (-1).
struct WheelServo {
  std::uint8_t id{1};
  int mounting{1};  // +1 | -1
};

//! The robot as the simulator builds it: body, wheels and servos from the robot description,
//! tyres and body surface from the sim's config.
struct SimRobot {
  double mass{0};
  double inertia{0};  // about the axle midpoint
  double com_offset{0};
  double wheel_radius{0};
  double wheel_separation{0};
  double footprint_back{0};
  double footprint_front{0};
  double footprint_half_width{0};
  double traction_friction{0};
  double lateral_friction{0};
  double rolling_resistance{0};
  double body_friction{0};
  WheelServo left;
  WheelServo right;
  double torque_constant{0};  // [N m/A] of the emulated servos
};

//! The one place the description and the sim's config become the simulated robot. Validates
//! both (config::ConfigError naming the key).
SimRobot make_sim_robot(const RobotDescription& description, const RobotParams& tyres);

}  // namespace duo::sim
