#include "duo/dynamixel_emulation/motor_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace duo::hardware_bridge {

double SpeedTorqueLine::current(double commanded, double velocity, double supply) const {
  const double resistance = rated_voltage / stall_current;
  const double back_emf = rated_voltage / no_load_speed * velocity;
  return std::clamp(commanded, (-supply - back_emf) / resistance, (supply - back_emf) / resistance);
}

double SpeedTorqueLine::duty(double current, double velocity, double supply) const {
  if (!(supply > 0)) return 0.0;
  const double volts =
      rated_voltage / stall_current * current + rated_voltage / no_load_speed * velocity;
  return std::clamp(volts / supply, -1.0, 1.0);
}

void SpeedTorqueLine::validate() const {
  for (const auto& [name, value] :
       {std::pair{"stall_current", stall_current}, std::pair{"no_load_speed", no_load_speed},
        std::pair{"rated_voltage", rated_voltage}}) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("motor ") + name + " must be > 0, got " +
                                  std::to_string(value));
    }
  }
}

InertiaMotorModel::InertiaMotorModel(double inertia, double damping, ShaftState start)
    : inertia_(inertia), damping_(damping), state_(start) {
  if (!(inertia > 0) || !std::isfinite(inertia)) {
    throw std::invalid_argument("inertia must be > 0, got " + std::to_string(inertia));
  }
  if (!(damping >= 0) || !std::isfinite(damping)) {
    throw std::invalid_argument("damping must be >= 0, got " + std::to_string(damping));
  }
}

ShaftState InertiaMotorModel::advance(double torque, std::chrono::nanoseconds now) {
  if (!started_) {
    started_ = true;
    last_ = now;
    return state_;
  }
  const double dt = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  if (dt <= 0) return state_;
  const double w0 = state_.velocity;
  if (damping_ > 0) {
    // ω(t) = ω∞ + (ω0 - ω∞) e^{-t/T}, T = J/b, ω∞ = τ/b; θ is its integral.
    const double w_inf = torque / damping_;
    const double tau_c = inertia_ / damping_;
    const double decay = std::exp(-dt / tau_c);
    state_.velocity = w_inf + (w0 - w_inf) * decay;
    state_.angle += w_inf * dt + (w0 - w_inf) * tau_c * (1 - decay);
  } else {
    const double a = torque / inertia_;
    state_.angle += w0 * dt + 0.5 * a * dt * dt;
    state_.velocity = w0 + a * dt;
  }
  return state_;
}

}  // namespace duo::hardware_bridge
