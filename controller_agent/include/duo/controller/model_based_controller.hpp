#pragma once
// The model-based controller of Eq. 18: tau = Bbar^+ (Mbar v^d' + Cbar v^d), with v^d from
// Eq. 19, on the known (nominal) parameters.

#include "duo/controller/tracking_controller.hpp"

namespace duo::controller {

struct ModelBasedConfig {
  RobotParams model;       // the parameters the controller believes (Table I)
  TrackingGains gains;
  double torque_limit{1.5};  // [N m] per wheel
  //! Optional velocity feedback K_v (v^d - v) added to v^d' [1/s]. Zero (the default) is the
  //! paper's Eq. 18 exactly; see docs/control.md for why it is there.
  Vec2 velocity_feedback{Vec2::Zero()};
  void validate() const;
};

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
