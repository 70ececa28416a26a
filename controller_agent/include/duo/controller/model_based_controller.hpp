#pragma once
// The model-based controller of Eq. 18: tau = Bbar^+ (Mbar v^d' + Cbar v^d), with v^d from
// Eq. 19, on the known (nominal) parameters.

#include "duo/common/config/eigen.hpp"
#include "duo/controller/tracking_controller.hpp"

namespace duo::controller {

//! The model-based controller's own setting: the `model:` section of duo-controller.yaml.
struct ModelBasedGains {
  //! Optional velocity feedback K_v (v^d - v) added to v^d' [1/s]. Zero (the default) is the
  //! paper's Eq. 18 exactly; see docs/control.md for why it is there.
  Vec2 velocity_feedback{Vec2::Zero()};

  template <typename Archive>
  void describe(Archive& a) {
    a.field("velocity_feedback", velocity_feedback, "1/s", duo::config::Rule::non_negative(),
            "K_v [nu, omega]; 0 = the paper's Eq. 18 exactly");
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
