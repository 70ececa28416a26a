#pragma once
// The kinematic tracking law of Eqs. 19-20: the desired velocity v^d that brings the robot
// onto its reference, and its time derivative (which Eq. 18 and Eq. 25 both need).

#include "duo/common/config/fields.hpp"
#include "duo/controller/dynamics.hpp"
#include "duo/controller/reference.hpp"

namespace duo::controller {

//! k1 [1/s], k2 [1/m^2], k3 [1/s] of Eq. 19.
struct TrackingGains {
  double k1{3.0};
  double k2{60.0};
  double k3{5.0};

  template <typename Archive>
  void describe(Archive& a) {
    using duo::config::Rule;
    a.field("k1", k1, "1/s", Rule::positive(), "along-track gain");
    a.field("k2", k2, "1/m^2", Rule::positive(), "cross-track gain (times nu^r)");
    a.field("k3", k3, "1/s", Rule::positive(), "heading gain");
  }
};

//! Eq. 20, expressed in the robot frame (as in [29] and Kanayama's law it builds on):
//! (e_x, e_y) = R(phi)^T (p^r - p), e_phi = wrap(phi^r - phi).
struct TrackingErrors {
  double ex{0}, ey{0}, ephi{0};
  double position() const;  // sqrt(ex^2 + ey^2) [m]
};
TrackingErrors tracking_errors(const Vec3& q, const Vec3& q_ref);

struct DesiredVelocity {
  Vec2 v_d{Vec2::Zero()};      // (nu^d, omega^d)
  Vec2 v_d_dot{Vec2::Zero()};  // its time derivative along the current motion
  TrackingErrors errors;
};

//! Eq. 19 with `point_offset` a = P0's distance ahead of the wheel axle:
//!   nu^d    = nu^r cos e_phi + k1 (e_x + a (1 - cos e_phi))
//!   omega^d = omega^r + k2 nu^r (e_y - a sin e_phi) + k3 sin e_phi
//! (the a-terms turn P0's errors into the axle's). The derivative is analytic: it uses the
//! measured v for the robot's motion and the reference's v^r, v^r'.
DesiredVelocity desired_velocity(const TrackingGains& gains, double point_offset, const Vec3& q,
                                 const Vec2& v, const ReferenceSample& ref);

}  // namespace duo::controller
