#pragma once
// What turns an emulated servo's torque into shaft motion. A unit test plugs in a simple
// inertia; the simulator leaves the model out and sets the shaft state from its physics.

#include <chrono>

namespace duo::hardware_bridge {

//! The wheel shaft in the servo's own frame (normal Drive Mode, counter-clockwise positive
//! seen from the horn): what Present Position/Velocity report before the Drive Mode reverse.
struct ShaftState {
  double angle{0};     // [rad], continuous (multi-turn)
  double velocity{0};  // [rad/s]
};

class MotorModel {
 public:
  virtual ~MotorModel() = default;
  //! Advances the shaft to `now` (emulator clock) under `torque` [N·m, servo frame], the
  //! torque the motor produced since the previous call, and returns the new state.
  virtual ShaftState advance(double torque, std::chrono::nanoseconds now) = 0;
};

//! J dω/dt = τ - b ω, integrated exactly between calls (constant torque over each step).
class InertiaMotorModel final : public MotorModel {
 public:
  //! `inertia` [kg·m²] > 0, `damping` [N·m·s/rad] >= 0. Throws std::invalid_argument.
  InertiaMotorModel(double inertia, double damping, ShaftState start = {});
  ShaftState advance(double torque, std::chrono::nanoseconds now) override;

 private:
  double inertia_;
  double damping_;
  ShaftState state_;
  bool started_{false};
  std::chrono::nanoseconds last_{0};
};

}  // namespace duo::hardware_bridge
