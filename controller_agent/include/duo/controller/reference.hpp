#pragma once
// The reference a robot tracks, built from its time-stamped plan trajectory (plan.md):
// q^r(t), v^r(t) = (nu^r, omega^r) and their derivatives at any instant.

#include <string>
#include <vector>

#include "duo/controller/cubic_spline.hpp"
#include "duo/controller/dynamics.hpp"

namespace duo::controller {

//! One plan point [s, m, m, rad]: the same shape as duo::core::TrajectoryPoint, kept here so
//! this library depends on neither the planner's code nor DDS.
struct PlanPoint {
  double t{0}, x{0}, y{0}, phi{0};
};

struct ReferenceSample {
  Vec3 q{Vec3::Zero()};      // x^r, y^r, phi^r (phi unwrapped, continuous in time)
  Vec2 v{Vec2::Zero()};      // nu^r, omega^r
  Vec2 v_dot{Vec2::Zero()};  // their time derivatives
  double lateral_speed{0};   // |velocity across the heading| the plan asks for [m/s]
  bool before_start{false};
  bool after_end{false};
};

//! Cubic (C2, clamped) interpolation of x, y and unwrapped phi. The differential-drive model
//! moves only along the heading, so nu^r is the projection of the path velocity onto the
//! heading (negative when the plan backs up), omega^r = phi^r', and the sideways remainder is
//! reported as lateral_speed (the plan's own inconsistency; the feedback absorbs it).
class Reference {
 public:
  //! Throws std::invalid_argument naming the bad point (fewer than 2 points, time not
  //! increasing, non-finite values).
  explicit Reference(const std::vector<PlanPoint>& points);

  //! The reference at plan time t [s] (t = 0 is point 0's instant when the plan's t starts at
  //! 0). Before the first point it holds the first pose, after the last the last, at rest.
  ReferenceSample at(double t) const;
  double start_time() const { return x_.front_time(); }
  double end_time() const { return x_.back_time(); }

 private:
  CubicSpline x_, y_, phi_;
};

//! Unwraps headings so consecutive values differ by at most pi.
std::vector<double> unwrap_headings(const std::vector<double>& phi);

//! Wraps an angle into (-pi, pi].
double wrap_angle(double a);

}  // namespace duo::controller
