#pragma once
// One robot's wheels as an emulated XM430 pair on a pseudo-terminal (the hardware bridge's
// emulator): Goal Current comes out as shaft torque (the emulator applies the torque constant
// and the current limit), the simulated wheels go back in as Present Position/Velocity.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/sim/sim_clock.hpp"
#include "duo/sim/world.hpp"

namespace duo::sim {

//! The servos of one robot as make_sim_robot sets them up from the robot description.
struct ServoLinkOptions {
  WheelServo left;  // id and mounting (WheelServo, params.hpp)
  WheelServo right;
  double torque_constant{0};   // [N m/A], the description's
  std::filesystem::path link;  // a symlink to the pty (e.g. <pty-dir>/left); empty: none
  int realtime_priority{0};    // SCHED_FIFO of the answering thread (threads.servos); 0: none

  static ServoLinkOptions of(const SimRobot& robot, std::filesystem::path link = {},
                             int realtime_priority = 0) {
    return {robot.left, robot.right, robot.torque_constant, std::move(link), realtime_priority};
  }
};

class ServoLink {
 public:
  //! Opens the pty; throws std::runtime_error (openpty, the symlink) or std::invalid_argument
  //! (a mounting sign other than +-1, the same ID twice).
  ServoLink(Side side, std::shared_ptr<SimClock> clock, const ServoLinkOptions& options);

  Side side() const { return side_; }
  //! What `duo-bridge --port` opens: the symlink when there is one, else /dev/pts/N.
  std::string port() const { return bus_->port(); }
  std::string device() const { return bus_->slave_path(); }

  //! Before a physics step: the torque each servo produces now becomes the wheel's torque.
  void apply_torques(World& world);
  //! After a physics step: the wheels' angle and velocity become the shafts' state.
  void report_wheels(const World& world);
  //! Why this robot's wheels count as driven now, or nullopt: a servo whose Goal Current would
  //! come out as torque (non-zero, torque enabled in current mode, no watchdog trip or
  //! shutdown), i.e. what apply_torques would apply. A Goal Current with torque off drives
  //! nothing (a mode change sets it to the Current Limit, so an idle servo often has one).
  std::optional<std::string> driven(std::chrono::nanoseconds now);

  hardware_bridge::EmulatedBus& bus() { return *bus_; }

 private:
  Side side_;
  std::shared_ptr<SimClock> clock_;
  ServoLinkOptions options_;
  std::unique_ptr<hardware_bridge::EmulatedBus> bus_;
};

}  // namespace duo::sim
