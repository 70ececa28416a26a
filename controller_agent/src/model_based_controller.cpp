#include "duo/controller/model_based_controller.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace duo::controller {

namespace {
constexpr double kGravity = 9.81;       // [m/s^2]
constexpr double kSignBand_mps = 5e-3;  // a wheel's speed where the friction's sign turns
}  // namespace

Vec2 rolling_resistance_torque(const RobotParams& model, double c_rr, const Vec2& v_d) {
  // Every wheel carries half the weight (the casters' share neglected, as the simulator does).
  const double torque = model.wheel_radius * c_rr * model.mass * kGravity / 2.0;
  const double right = v_d.x() + model.half_track * v_d.y();
  const double left = v_d.x() - model.half_track * v_d.y();
  return torque * Vec2(std::tanh(right / kSignBand_mps), std::tanh(left / kSignBand_mps));
}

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
  // Signed by the desired speed, not the measured one: that dithers around zero at rest.
  const Vec2 tau =
      r.B_bar.partialPivLu().solve(r.M_bar * accel + r.C_bar * out.desired.v_d) +
      rolling_resistance_torque(config_.model, config_.rolling_resistance, out.desired.v_d);
  const Saturated s = saturate(tau, config_.torque_limit);
  out.torque = to_wheels(s.tau);
  out.saturated = s.saturated;
  return out;
}

}  // namespace duo::controller
