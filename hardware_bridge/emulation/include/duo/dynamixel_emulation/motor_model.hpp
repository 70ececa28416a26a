#pragma once
// What turns an emulated servo's torque into shaft motion. A unit test plugs in a simple
// inertia; the simulator leaves the model out and sets the shaft state from its physics.

#include <chrono>

#include "duo/hardware_bridge/control_table.hpp"

namespace duo::hardware_bridge {

//! The wheel shaft in the servo's own frame (normal Drive Mode, counter-clockwise positive
//! seen from the horn): what Present Position/Velocity report before the Drive Mode reverse.
struct ShaftState {
  double angle{0};     // [rad], continuous (multi-turn)
  double velocity{0};  // [rad/s]
};

//! What the servo's H-bridge can drive through its DC motor: the speed-torque line of the
//! datasheet, from stall (stall_current at rest) to no-load speed (no current), both at
//! rated_voltage. The motor is a resistance R = V_rated / I_stall behind a back EMF
//! k_e w, k_e = V_rated / w_no_load (the gearbox's losses folded in, so that both datasheet
//! points hold). With supply V, the current in the servo frame is held within
//! [(-V - k_e w) / R, (V - k_e w) / R]: the current loop gets the goal only while the voltage
//! suffices, and a shaft driven past the no-load speed brakes.
struct SpeedTorqueLine {
  double stall_current{xm430::kStallCurrentA};       // [A]
  double no_load_speed{xm430::kNoLoadSpeedRadPerS};  // [rad/s]
  double rated_voltage{xm430::kRatedVoltageV};       // [V]

  //! The current that flows for `commanded` [A, servo frame] at shaft speed `velocity`
  //! [rad/s, servo frame] with `supply` [V] at the motor (input voltage times PWM Limit).
  double current(double commanded, double velocity, double supply) const;
  //! The duty cycle [-1, 1] that drives `current` at `velocity` from `supply`.
  double duty(double current, double velocity, double supply) const;
  //! Throws std::invalid_argument unless every value is finite and positive.
  void validate() const;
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
