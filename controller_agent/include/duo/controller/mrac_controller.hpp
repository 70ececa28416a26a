#pragma once
// Model reference adaptive control, Eqs. 21-26, with adaptive laws from a Lyapunov function
// in the manner of Canigur & Ozkan (2012). The derivation is in docs/control.md.
//
//   reference model   X_m' = -K X_m + u_m,  X_m = v^d,  u_m = v^d' + K v^d        (24, 25)
//   control           u = -K X + u_m - Delta_X X + Delta_m u_m - Delta_b           (26)
//   torque            tau_bar = Mbar_k u + Cbar_k v,  tau = Bbar_k^-1 tau_bar       (23')
//   adaptive laws     e = X - X_m,  with P = Q (2K)^-1 (A_m^T P + P A_m = -Q):
//                     Delta_X' =  Gx  (P e) X^T,  Delta_m' = -Gm (P e) u_m^T,
//                     Delta_b' =  Gb  (P e),      each with a sigma-modification leak
//                     (- sigma Delta), projected onto a box, frozen while the torque saturates.

#include "duo/common/config/eigen.hpp"
#include "duo/controller/tracking_controller.hpp"

namespace duo::controller {

//! The adaptive laws' settings: the `mrac:` section of duo-controller.yaml.
struct MracGains {
  Vec2 k{8.0, 8.0};            // K = diag(k): the reference model's bandwidth [1/s]
  Vec2 q{1.0, 1.0};            // Q = diag(q) of the Lyapunov equation
  Vec2 gamma_x{200.0, 200.0};  // adaptation gains per channel (nu row, omega row)
  Vec2 gamma_m{50.0, 5.0};
  Vec2 gamma_b{400.0, 400.0};
  double bound_x{20.0};  // |Delta_X(i,j)| <= bound_x [1/s]
  double bound_m{1.0};   // |Delta_m(i,j)| <= bound_m (1: up to twice the known inertia)
  double bound_b{10.0};  // |Delta_b(i)| <= bound_b [m/s^2, rad/s^2]
  //! Sigma-modification leak [1/s]: without it, noise on the measured velocity correlates
  //! with itself in e X^T and drifts Delta_X and Delta_m to their bounds (docs/control.md).
  double sigma{0.1};

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("k", k, "1/s", Rule::positive(), "reference model bandwidth K [nu, omega]");
    a.field("q", q, "", Rule::positive(), "Q of the Lyapunov equation");
    a.field("gamma_x", gamma_x, "", Rule::positive(), "adaptation gain of Delta_X per row");
    a.field("gamma_m", gamma_m, "", Rule::positive(), "adaptation gain of Delta_m per row");
    a.field("gamma_b", gamma_b, "", Rule::positive(), "adaptation gain of Delta_b per row");
    a.field("bound_x", bound_x, "1/s", Rule::positive(), "projection box of Delta_X");
    // Delta_m = -1 would cancel u_m entirely (a robot with no inertia): at most 1.
    a.field("bound_m", bound_m, "", Rule::above_up_to(0, 1), "projection box of Delta_m");
    a.field("bound_b", bound_b, "m/s^2", Rule::positive(), "projection box of Delta_b");
    a.field("sigma", sigma, "1/s", Rule::non_negative(), "sigma-modification leak");
  }
};

//! Everything MracController needs: the known plant and the adaptive laws' settings.
struct MracConfig : KnownPlant, MracGains {
  template <typename Archive>
  void describe(Archive& a) {
    KnownPlant::describe(a);
    MracGains::describe(a);
  }
};

class MracController final : public TrackingController {
 public:
  explicit MracController(const MracConfig& config);
  ControlOutput compute(const ControlInput& in) override;
  void reset() override;
  std::string name() const override { return "mrac"; }
  std::optional<AdaptiveState> adaptive_state() const override { return state_; }
  //! The P of the adaptive laws (diagonal because K and Q are).
  Mat2 lyapunov_p() const { return p_; }

 private:
  void adapt(const Vec2& pe, const Vec2& x, const Vec2& u_m, double dt);

  MracConfig config_;
  Mat2 k_;
  Mat2 p_;
  AdaptiveState state_;
};

}  // namespace duo::controller
