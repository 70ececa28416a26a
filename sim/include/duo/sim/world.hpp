#pragma once
// The simulated world, top-down: the map as static boxes, two differential-drive robots driven
// by wheel torques, the net as a chain of links between their backs, and the objects. Fixed
// step; no threads, no clock, no DDS: the caller steps it (docs/simulator.md has the model).

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/grid.hpp"
#include "duo/sim/params.hpp"

namespace duo::sim {

enum class Side { kLeft = 0, kRight = 1 };
const char* to_string(Side side);  // "left" | "right"
inline constexpr std::array<Side, 2> kSides{Side::kLeft, Side::kRight};
inline int index(Side side) { return static_cast<int>(side); }

struct ObjectSetup {
  core::Vec2 position{core::Vec2::Zero()};
  double size{0.05};   // cube side [m]
  double mass{0.025};  // [kg]
};

//! What a world is built from (setup_from_scenario fills it from a scenario).
struct WorldSetup {
  core::OccupancyGrid grid;
  std::array<core::Pose2, 2> start;  // indexed by Side
  double net_length{0.0};            // between the anchor points [m]; 0 = no net
  std::vector<ObjectSetup> objects;
};

//! One wheel, as its servo sees it: positive = the robot moving forward.
struct WheelState {
  double angle{0.0};     // integrated [rad]
  double velocity{0.0};  // [rad/s]
  double torque{0.0};    // applied at the shaft [N m]
};

struct RobotState {
  core::Pose2 pose;                  // of the wheel-axle midpoint (base_footprint)
  double v{0.0};                     // forward speed of the axle midpoint [m/s]
  double omega{0.0};                 // [rad/s]
  double lateral_v{0.0};             // sideways speed of the axle midpoint (side slip) [m/s]
  std::array<WheelState, 2> wheels;  // [0] left wheel, [1] right wheel
};

struct ObjectState {
  core::Vec2 position{core::Vec2::Zero()};
  double yaw{0.0};
  bool in_net{false};  // centre inside the polygon of the net closed by its anchors' chord
};

//! Contact events counted since the start or the last reset (World::restart_as): each begin
//! of touching between two bodies.
struct ContactCounts {
  std::uint64_t robot_robot{0};
  std::uint64_t robot_obstacle{0};  // walls of the map and its border
  std::uint64_t robot_object{0};
};

class World {
 public:
  //! Both robots are `robot` (default: the built-in TurtleBot3 Waffle Pi, as
  //! load_robot_description("") gives it) with the tyres of `params.robot`. Throws
  //! std::invalid_argument when the setup cannot be built (a net shorter than the robots'
  //! anchor distance) and config::ConfigError on a bad parameter.
  World(const WorldSetup& setup, const SimParams& params, const RobotDescription& robot = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  //! Shaft torques [N m] held until changed; positive drives the robot forward. The force a
  //! wheel puts on the floor is limited by traction (traction_friction * normal load).
  void set_wheel_torques(Side side, double left, double right);
  //! Advances one fixed step.
  void step();
  //! A reset (Simulation::reset): this world takes the bodies of `fresh`, a world just built
  //! from the same setup (robots, net and objects at their start, at rest, no torque), while
  //! its own clock (time, steps) and its wheels' integrated angles go on: simulated time never
  //! runs backwards and the servos' encoders do not jump. The contact counts restart from
  //! zero (fresh's). `fresh` is left holding this world's old bodies, for its owner to free.
  void restart_as(World& fresh);

  double time() const;  // simulated seconds since the start
  std::uint64_t steps() const;
  double step_size() const;
  //! The robot both bodies are built from (make_sim_robot).
  const SimRobot& sim_robot() const;

  RobotState robot(Side side) const;
  std::vector<ObjectState> objects() const;
  //! The chain's points: the left anchor, every joint, the right anchor (empty without a net).
  std::vector<core::Vec2> net_points() const;
  //! World position of a robot's net anchor (the middle of its back edge).
  core::Vec2 anchor(Side side) const;
  int net_links() const;
  double net_link_length() const;
  double net_length() const;
  ContactCounts contacts() const;
  //! The static boxes the map became, in metres: centre and size (for plots and tests).
  struct StaticBox {
    core::Vec2 center, size;
  };
  const std::vector<StaticBox>& static_boxes() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duo::sim
