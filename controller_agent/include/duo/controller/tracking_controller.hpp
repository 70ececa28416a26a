#pragma once
// What every trajectory-tracking controller of this component takes and gives, one cycle at a
// time (100 Hz). Pure computation: no clocks, no I/O, time passed in.

#include <optional>
#include <string>

#include "duo/common/robot_description.hpp"
#include "duo/controller/dynamics.hpp"
#include "duo/controller/reference.hpp"
#include "duo/controller/tracking_law.hpp"

namespace duo::controller {

//! What both controllers are told of the robot: the known model, Eq. 19's gains and the
//! wheels' torque limit (the agent fills them from the robot description and its config).
struct KnownPlant {
  RobotParams model{RobotParams::table_one()};  // the parameters the controller believes
  TrackingGains gains;                          // Eq. 19
  double torque_limit{duo::RobotDescription{}.torque_limit};  // [N m] per wheel

  template <typename Archive>
  void describe(Archive& a) {
    a.section("robot", model, "the known model");
    a.section("tracking", gains, "Eq. 19");
    a.field("torque_limit", torque_limit, "N m", duo::config::Rule::positive(), "per wheel");
  }
};

struct WheelTorques {
  double left{0};   // [N m], + drives the robot forward
  double right{0};  // [N m]
};

struct ControlInput {
  Vec3 q{Vec3::Zero()};  // measured pose of P0
  Vec2 v{Vec2::Zero()};  // measured (nu, omega)
  ReferenceSample ref;
  double dt{0.01};   // [s] since the previous cycle (the adaptive laws integrate over it)
  bool adapt{true};  // false freezes adaptation (holding, or inputs not trusted)
};

struct ControlOutput {
  WheelTorques torque;
  bool saturated{false};  // the command was scaled down to the torque limit
  DesiredVelocity desired;
};

//! MRAC's learned parameters (Eq. 26) and the physical estimates drawn from them.
struct AdaptiveState {
  Mat2 delta_x{Mat2::Zero()};
  Mat2 delta_m{Mat2::Zero()};
  Vec2 delta_b{Vec2::Zero()};  // the bias extension (constant drag), see docs/control.md
  double payload_mass{0};      // [kg] extra mass: m_k * Delta_m(0,0)
  double drag_force{0};        // [N] extra longitudinal drag: -m_k * Delta_b(0)
};

class TrackingController {
 public:
  virtual ~TrackingController() = default;
  virtual ControlOutput compute(const ControlInput& in) = 0;
  //! Forgets whatever the controller has learned.
  virtual void reset() = 0;
  virtual std::string name() const = 0;  // "model" | "mrac"
  virtual std::optional<AdaptiveState> adaptive_state() const { return std::nullopt; }
};

//! Wheel torques (tau_right, tau_left) limited to |tau| <= limit by scaling both together, so
//! the direction of (force, moment) is kept; reports whether it had to.
struct Saturated {
  Vec2 tau;
  bool saturated{false};
};
Saturated saturate(const Vec2& tau, double limit);

inline WheelTorques to_wheels(const Vec2& tau) { return {tau.y(), tau.x()}; }

}  // namespace duo::controller
