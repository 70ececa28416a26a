#include "duo/controller/model_based_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace duo::controller {

void ModelBasedConfig::validate() const {
  model.validate();
  gains.validate();
  if (!std::isfinite(torque_limit) || torque_limit <= 0.0) {
    throw std::invalid_argument("torque_limit must be > 0, got " + std::to_string(torque_limit));
  }
  if (!velocity_feedback.allFinite() || (velocity_feedback.array() < 0.0).any()) {
    throw std::invalid_argument("model.velocity_feedback must be >= 0");
  }
}

ModelBasedController::ModelBasedController(const ModelBasedConfig& config) : config_(config) {
  config_.validate();
}

ControlOutput ModelBasedController::compute(const ControlInput& in) {
  ControlOutput out;
  out.desired = desired_velocity(config_.gains, config_.model.point_offset, in.q, in.v, in.ref);
  const ReducedModel r = reduced_model(config_.model, in.q, in.v);
  const Vec2 accel =
      out.desired.v_d_dot + config_.velocity_feedback.cwiseProduct(out.desired.v_d - in.v);
  // Bbar = (1/r) [[1, 1], [R - ..., -R - ...]] is square and invertible, so Bbar^+ = Bbar^-1.
  const Vec2 tau = r.B_bar.partialPivLu().solve(r.M_bar * accel + r.C_bar * out.desired.v_d);
  const Saturated s = saturate(tau, config_.torque_limit);
  out.torque = to_wheels(s.tau);
  out.saturated = s.saturated;
  return out;
}

}  // namespace duo::controller
