#pragma once
// The model-based controller of Eq. 18: tau = Bbar^+ (Mbar v^d' + Cbar v^d), with v^d from
// Eq. 19, on the known (nominal) parameters, plus the wheels' known rolling resistance.

#include "duo/common/config/eigen.hpp"
#include "duo/controller/tracking_controller.hpp"

namespace duo::controller {

//! The model-based controller's own setting: the `model:` section of duo-controller.yaml.
struct ModelBasedGains {
  //! Optional velocity feedback K_v (v^d - v) added to v^d' [1/s]. Zero (the default) is the
  //! paper's Eq. 18 exactly; see docs/control.md for why it is there.
  Vec2 velocity_feedback{Vec2::Zero()};
  //! C_rr: each wheel's rolling resistance C_rr m g / 2 that the nominal model knows and
  //! feeds forward (r C_rr m g / 2 per wheel, signed by the wheel's desired speed). Eq. 12
  //! has no friction, and a pure feedforward law never makes up for a force it does not know:
  //! 0 leaves the robot 0.1 m/s short (docs/control.md). The default is the simulator's.
  double rolling_resistance{0.03};

  template <typename Archive>
  void describe(Archive& a) {
    a.field("velocity_feedback", velocity_feedback, "1/s", duo::config::Rule::non_negative(),
            "K_v [nu, omega]; 0 = the paper's Eq. 18 exactly");
    a.field("rolling_resistance", rolling_resistance, "", duo::config::Rule::in(0.0, 0.5),
            "C_rr per wheel fed forward; 0 = the paper's frictionless model");
  }
};

//! Everything ModelBasedController needs: the known plant and its own setting.
struct ModelBasedConfig : KnownPlant, ModelBasedGains {
  template <typename Archive>
  void describe(Archive& a) {
    KnownPlant::describe(a);
    ModelBasedGains::describe(a);
  }
};

//! The wheel torques (tau_right, tau_left) [N m] that balance a rolling resistance `c_rr` at
//! desired velocity `v_d` = (nu, omega): r c_rr m g / 2 against each wheel's rolling speed,
//! its sign smoothed over 5 mm/s so the torque never jumps as a wheel reverses (and vanishes
//! when the robot is to stand).
Vec2 rolling_resistance_torque(const RobotParams& model, double c_rr, const Vec2& v_d);

class ModelBasedController final : public TrackingController {
 public:
  explicit ModelBasedController(const ModelBasedConfig& config);
  ControlOutput compute(const ControlInput& in) override;
  void reset() override {}
  std::string name() const override { return "model"; }

 private:
  ModelBasedConfig config_;
};

}  // namespace duo::controller
