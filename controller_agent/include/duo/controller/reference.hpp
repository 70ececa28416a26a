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

//! Cubic (C2, clamped) interpolation of x, y and unwrapped phi, the headings first turned
//! along the motion (headings_along_motion). The differential-drive model moves only along the
//! heading, so nu^r is the projection of the path velocity onto the heading (negative when the
//! plan backs up), omega^r = phi^r', and the sideways remainder is reported as lateral_speed.
class Reference {
 public:
  //! Throws std::invalid_argument naming the bad point (fewer than 2 points, time not
  //! increasing, non-finite values).
  explicit Reference(const std::vector<PlanPoint>& points);

  //! The reference at plan time t [s] (t = 0 is point 0's instant when the plan's t starts at
  //! 0). Before the first point it holds the plan's first pose, after the last its last (with
  //! the plan's own headings there: holding turns the robot to its goal heading), at rest.
  ReferenceSample at(double t) const;
  double start_time() const { return x_.front_time(); }
  double end_time() const { return x_.back_time(); }

 private:
  CubicSpline x_, y_, phi_;
  double start_heading_{0}, end_heading_{0};  // the plan's, unwrapped beside phi_'s ends
};

//! The headings a differential-drive robot can follow through `points` (times and positions
//! unchanged). A plan may point a robot up to 0.35 rad away from where it moves (plan.md,
//! check 8), but the robot moves only along its heading, and Eq. 19 settles such a reference
//! with a lateral error of k3 sin(e_phi) / (k2 nu^r): 0.11 m at 0.3 rad and 0.23 m/s with the
//! default gains. So where the plan moves, point i's heading becomes the direction of its
//! steps in and out (their mean, weighted by length; a step more than 90 degrees from the
//! plan's heading counts reversed, as the plan backs up along it), and of further steps on
//! both sides while they add up to less than kAlongMotionChord, up to kMotionWindow each side
//! (a plan creeping at 2 cm/s: its errors grow fastest, as k2 nu^r is smallest). Where the
//! plan turns in place or stands (less than kTurnInPlaceChord of steps in that window), the
//! plan's heading stays; up to kAlongMotionChord the two blend, so the heading never jumps.
std::vector<PlanPoint> headings_along_motion(std::vector<PlanPoint> points);
inline constexpr double kTurnInPlaceChord = 0.01;  // [m] (two steps of check 8's 0.01 m floor)
inline constexpr double kAlongMotionChord = 0.03;  // [m]
inline constexpr std::size_t kMotionWindow = 10;   // steps on each side (2 s at 0.2 s a step)

//! Unwraps headings so consecutive values differ by at most pi.
std::vector<double> unwrap_headings(const std::vector<double>& phi);

//! Wraps an angle into (-pi, pi].
double wrap_angle(double a);

}  // namespace duo::controller
