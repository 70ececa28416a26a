#pragma once
// Small worlds for the physics tests: an open rectangular room, robots where a test puts them.

#include <cmath>

#include "duo/sim/world.hpp"

namespace duo::sim::test {

//! An empty room of width x height metres (5 cm cells), closed by its border.
inline WorldSetup open_room(double width, double height) {
  WorldSetup setup;
  setup.grid = core::OccupancyGrid(static_cast<int>(std::lround(width / 0.05)),
                                   static_cast<int>(std::lround(height / 0.05)), 0.05);
  return setup;
}

//! A wheel torque that holds a robot's forward speed near `v_ref` (a P loop on the speed, as a
//! stand-in for the controller), with equal-and-opposite parts for `omega_ref`.
inline void hold_speed(World& world, Side side, double v_ref, double omega_ref = 0.0,
                       double gain = 20.0) {
  const RobotState s = world.robot(side);
  const double common = gain * (v_ref - s.v) * 0.033;
  const double diff = gain * 0.3 * (omega_ref - s.omega) * 0.033;
  world.set_wheel_torques(side, common - diff, common + diff);
}

}  // namespace duo::sim::test
