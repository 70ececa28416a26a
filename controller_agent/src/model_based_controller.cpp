#include "duo/controller/model_based_controller.hpp"

#include <Eigen/Dense>

namespace duo::controller {

ModelBasedController::ModelBasedController(const ModelBasedConfig& config) : config_(config) {
  duo::config::validate(config_, "model-based controller");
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
