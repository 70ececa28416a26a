#pragma once
// When a plan's points are driven: the plan's own clock (a point every step_time), slowed
// where the wheels cannot keep it.
//
// A plan's steps are bounded in length and turn (scenario.md: 0.05 m and 0.1 rad per 0.2 s),
// which puts a wheel's rim up to 0.32 m/s, and it starts and ends at full speed. The
// XM430-W210 turns a 33 mm wheel at 0.266 m/s with no load at all (docs/simulator.md, "The
// motor"), and a robot at that speed has no torque left to turn or to catch up: it leaves
// the plan, sideways, and the net's chord with it. So the mission drives each step in the
// plan's step_time or longer: long enough that the faster wheel of either robot stays within
// `wheel_speed`, and changes speed by at most `wheel_acceleration`, from rest at the first
// point to rest at the last. Both robots share one clock, so point i of both is still driven
// at the same instant: the duo's geometry (the net's chord, the objects it gathers) is the
// plan's. What changes is only when.

#include "duo/common/config/fields.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/core/plan.hpp"

namespace duo::mission {

//! `mission.pacing:` in duo's config file.
struct PacingLimits {
  //! 80 % of the XM430-W210's no-load rim speed on the 33 mm wheel (0.266 m/s): the rest is
  //! the feedback's room.
  double wheel_speed{0.21};        // [m/s]
  double wheel_acceleration{0.3};  // [m/s^2]
  //! R [m]: the shipped robot description's, which the robots' programs read too.
  double half_track{RobotDescription{}.half_track()};

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("wheel_speed", wheel_speed, "m/s", Rule::above_up_to(0, 10),
            "the faster wheel's rim speed a step is driven at most");
    a.field("wheel_acceleration", wheel_acceleration, "m/s^2", Rule::above_up_to(0, 100),
            "how fast that rim speed changes at most, from rest at the start to rest at the end");
  }
};

struct PacedPlan {
  core::Plan plan;      //!< the plan's points with the times they are driven at
  double planned_s{0};  //!< the plan's own duration
  double paced_s{0};    //!< the driven one
  int slowed_steps{0};  //!< steps driven slower than the plan's step_time
};

//! `plan` with each step's time stretched to `limits` (see above); its points, step_time and
//! everything else unchanged. A plan of fewer than 2 points, or whose robots' lengths differ,
//! is returned as it is.
PacedPlan pace(const core::Plan& plan, const PacingLimits& limits);

}  // namespace duo::mission
