#include "duo/controller/mrac_controller.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace duo::controller {

namespace {
// Box projection: an update that would carry a parameter past its bound stops at the bound;
// one pointing back inside passes. With the diagonal gains used here this keeps the
// Lyapunov derivative non-positive (docs/control.md).
double project(double value, double rate, double dt, double bound) {
  return std::clamp(value + rate * dt, -bound, bound);
}
}  // namespace

MracController::MracController(const MracConfig& config) : config_(config) {
  duo::config::validate(config_, "mrac controller");
  k_ = config_.k.asDiagonal();
  // A_m = -K, so A_m^T P + P A_m = -Q has the diagonal solution P = Q / (2 K).
  p_ = Mat2::Zero();
  p_(0, 0) = config_.q.x() / (2.0 * config_.k.x());
  p_(1, 1) = config_.q.y() / (2.0 * config_.k.y());
}

void MracController::reset() { state_ = AdaptiveState{}; }

ControlOutput MracController::compute(const ControlInput& in) {
  ControlOutput out;
  out.desired = desired_velocity(config_.gains, config_.model.point_offset, in.q, in.v, in.ref);
  const Vec2& x = in.v;
  const Vec2& x_m = out.desired.v_d;
  const Vec2 u_m = out.desired.v_d_dot + k_ * x_m;  // Eq. 25
  const Vec2 u_k = -k_ * x + u_m;                   // Eq. 26, linear part
  const Vec2 u_a = -state_.delta_x * x + state_.delta_m * u_m - state_.delta_b;  // adaptive
  const Vec2 u = u_k + u_a;

  const ReducedModel r = reduced_model(config_.model, in.q, in.v);
  const Vec2 tau_bar = r.M_bar * u + r.C_bar * in.v;  // Eq. 23, v'-free form
  const Vec2 tau = r.B_bar.partialPivLu().solve(tau_bar);
  const Saturated s = saturate(tau, config_.torque_limit);
  out.torque = to_wheels(s.tau);
  out.saturated = s.saturated;

  // While the wheels saturate the plant does not see u, so the error says nothing about the
  // estimates: freeze them (no wind-up).
  if (in.adapt && !s.saturated && in.dt > 0.0) adapt(p_ * (x - x_m), x, u_m, in.dt);
  return out;
}

void MracController::adapt(const Vec2& pe, const Vec2& x, const Vec2& u_m, double dt) {
  AdaptiveState& st = state_;
  const double sigma = config_.sigma;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      st.delta_x(i, j) =
          project(st.delta_x(i, j), config_.gamma_x(i) * pe(i) * x(j) - sigma * st.delta_x(i, j),
                  dt, config_.bound_x);
      st.delta_m(i, j) =
          project(st.delta_m(i, j), -config_.gamma_m(i) * pe(i) * u_m(j) - sigma * st.delta_m(i, j),
                  dt, config_.bound_m);
    }
    st.delta_b(i) = project(st.delta_b(i), config_.gamma_b(i) * pe(i) - sigma * st.delta_b(i), dt,
                            config_.bound_b);
  }
  // Delta_m* = Mbar_k^-1 Mbar - I and Delta_b* = -Mbar_k^-1 f (docs/control.md), so the
  // longitudinal entries read directly as an extra mass and a drag force (+ = backwards).
  st.payload_mass = config_.model.mass * st.delta_m(0, 0);
  st.drag_force = -config_.model.mass * st.delta_b(0);
}

}  // namespace duo::controller
