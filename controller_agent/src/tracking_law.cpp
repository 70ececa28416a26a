#include "duo/controller/tracking_law.hpp"

#include <cmath>

namespace duo::controller {

double TrackingErrors::position() const { return std::hypot(ex, ey); }

TrackingErrors tracking_errors(const Vec3& q, const Vec3& q_ref) {
  const double s = std::sin(q.z()), c = std::cos(q.z());
  const double dx = q_ref.x() - q.x(), dy = q_ref.y() - q.y();
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(q_ref.z() - q.z())};
}

DesiredVelocity desired_velocity(const TrackingGains& g, double a, const Vec3& q, const Vec2& v,
                                 const ReferenceSample& ref) {
  DesiredVelocity out;
  const TrackingErrors e = tracking_errors(q, ref.q);
  out.errors = e;
  const double nu = v.x(), omega = v.y();
  const double nu_r = ref.v.x(), omega_r = ref.v.y();
  const double se = std::sin(e.ephi), ce = std::cos(e.ephi);

  // Axle errors (Eq. 19's d-terms).
  const double ex_a = e.ex + a * (1.0 - ce);
  const double ey_a = e.ey - a * se;
  out.v_d = {nu_r * ce + g.k1 * ex_a, omega_r + g.k2 * nu_r * ey_a + g.k3 * se};

  // Error rates. d/dt R^T(phi) = omega [[0,1],[-1,0]] R^T(phi); R^T p' = (nu, a omega) and
  // R^T p^r' = R(e_phi) (nu^r, a omega^r).
  const double ex_dot = omega * e.ey + (nu_r * ce - a * omega_r * se) - nu;
  const double ey_dot = -omega * e.ex + (nu_r * se + a * omega_r * ce) - a * omega;
  const double ephi_dot = omega_r - omega;
  const double ex_a_dot = ex_dot + a * se * ephi_dot;
  const double ey_a_dot = ey_dot - a * ce * ephi_dot;
  const double nu_r_dot = ref.v_dot.x(), omega_r_dot = ref.v_dot.y();
  out.v_d_dot = {nu_r_dot * ce - nu_r * se * ephi_dot + g.k1 * ex_a_dot,
                 omega_r_dot + g.k2 * (nu_r_dot * ey_a + nu_r * ey_a_dot) + g.k3 * ce * ephi_dot};
  return out;
}

}  // namespace duo::controller
