#pragma once
// Closed loop without DDS: the full dynamics (Eq. 12) integrated at 1 kHz, the controller at
// 100 Hz on measured pose and velocity (optionally noisy), against a plan's reference.

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "duo/controller/plant.hpp"
#include "duo/controller/tracking_controller.hpp"

namespace duo::controller::testing {

struct Disturbance {
  double payload_max{0};         // [kg] gathered linearly along the plan
  double drag_backward{0};       // [N] at full payload (the net), robot frame -x
  double drag_sideways{0};       // [N] at full payload, robot frame +y
  double drag_base{0};           // [N] backward drag of the empty net
  Vec2 drag_point{-0.12, 0.0};   // where the net pulls [m], robot frame
  double pose_noise{0};          // [m] standard deviation on x and y
  double heading_noise{0};       // [rad]
  double speed_noise{0};         // [m/s] per wheel: nu gets it / sqrt 2, omega / (sqrt 2 R)
  double rolling_resistance{0};  // C_rr: each wheel loses r C_rr m g / 2 against its rolling
};

// The torques (tau_right, tau_left) that reach the floor: each wheel's rolling resistance
// taken off, Coulomb with its sign smoothed over 1 mm/s (the simulator's, world.cpp).
inline Vec2 after_rolling_resistance(const Vec2& tau, const Plant& plant, double c_rr) {
  if (c_rr <= 0) return tau;
  const RobotParams& p = plant.params();
  const Vec2 v = plant.v();
  const double loss = p.wheel_radius * c_rr * p.mass * 9.81 / 2.0;
  return tau - loss * Vec2(std::tanh((v.x() + p.half_track * v.y()) / 1e-3),
                           std::tanh((v.x() - p.half_track * v.y()) / 1e-3));
}

struct LoopResult {
  double rms{0}, max{0};
  double max_abs_delta_x{0};  // largest |entry| of Delta_X seen over the run
  double max_abs_delta_m{0};
  double max_abs_delta_b{0};
  bool finite{true};
  int saturated_cycles{0};
  std::optional<AdaptiveState> final_state;
};

inline LoopResult run_closed_loop(TrackingController& controller, const Reference& ref,
                                  const RobotParams& truth, const Disturbance& dist,
                                  double tail = 3.0, unsigned seed = 5) {
  Plant plant(truth, ref.at(0).q);
  std::mt19937 rng{seed};
  std::normal_distribution<double> n01(0.0, 1.0);
  const double duration = ref.end_time() + tail;
  LoopResult r;
  double sum_sq = 0;
  long samples = 0;
  Vec2 tau = Vec2::Zero();
  const int steps = static_cast<int>(duration * 1000.0);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * 1e-3;
    const double progress = std::clamp(t / ref.end_time(), 0.0, 1.0);
    if (k % 10 == 0) {
      // The payload grows along the path; the net's drag grows with it.
      RobotParams p = truth;
      const double extra = dist.payload_max * progress;
      p.mass += extra;
      p.inertia += extra * (dist.drag_point.squaredNorm());
      plant.set_params(p);
      const double scale = dist.payload_max > 0 ? progress : 1.0;
      plant.set_body_force(
          {{-(dist.drag_base + dist.drag_backward * scale), dist.drag_sideways * scale},
           dist.drag_point});

      const ReferenceSample rs = ref.at(t);
      ControlInput in;
      in.q = plant.q() + Vec3(dist.pose_noise * n01(rng), dist.pose_noise * n01(rng),
                              dist.heading_noise * n01(rng));
      const double wheel_r = dist.speed_noise * n01(rng), wheel_l = dist.speed_noise * n01(rng);
      in.v = plant.v() +
             Vec2(0.5 * (wheel_r + wheel_l), (wheel_r - wheel_l) / (2.0 * truth.half_track));
      in.ref = rs;
      in.dt = 0.01;
      const ControlOutput out = controller.compute(in);
      tau = {out.torque.right, out.torque.left};
      r.saturated_cycles += out.saturated ? 1 : 0;
      const double err = (plant.q().head<2>() - rs.q.head<2>()).norm();
      r.finite = r.finite && std::isfinite(err) && tau.allFinite();
      if (!r.finite) break;
      sum_sq += err * err;
      ++samples;
      r.max = std::max(r.max, err);
      if (const auto st = controller.adaptive_state()) {
        r.max_abs_delta_x = std::max(r.max_abs_delta_x, st->delta_x.cwiseAbs().maxCoeff());
        r.max_abs_delta_m = std::max(r.max_abs_delta_m, st->delta_m.cwiseAbs().maxCoeff());
        r.max_abs_delta_b = std::max(r.max_abs_delta_b, st->delta_b.cwiseAbs().maxCoeff());
      }
    }
    plant.step(after_rolling_resistance(tau, plant, dist.rolling_resistance), 1e-3);
  }
  r.rms = samples > 0 ? std::sqrt(sum_sq / samples) : 0;
  r.final_state = controller.adaptive_state();
  return r;
}

}  // namespace duo::controller::testing
