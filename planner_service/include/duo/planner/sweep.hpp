#pragma once
// Whether the net gathers an object, beyond plan.md's check 6 (docs/planner.md, "Gathering as
// the net does it"). Check 6 asks for one instant with the centre inside a quadrilateral of
// the robots' points. The net is not there: it hangs from the middle of each robot's back
// edge (`anchor_back` behind the axle, 0.205 m on the Waffle Pi), so a chord of the plan that
// reaches a centre leaves the net's opening 0.2 m short of it, and a duo that then backs off
// gathers nothing. Here the object is carried as the net would carry it: it stays where it is
// until the net's opening passes over it moving forwards; held, it rides in the belly behind
// the opening while the duo moves on (a duo that turns round keeps it); an opening that falls
// back behind it lets it out where it is, and a later pass may catch it again. Gathered means
// held at the goal. Against the simulator's own in-net flag (a polygon of the chain's joints)
// it got every final state of seven missions right (docs/planner.md).

#include <utility>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner {

//! Where the net hangs from the robots and how long it is.
struct NetGeometry {
  double length{1.45};         // d_max [m]
  double anchor_back{-0.205};  // the anchor along each robot's heading from its pose point [m]
};

//! The net's opening at point k: the left and the right anchor.
std::pair<core::Vec2, core::Vec2> net_opening(const DuoPath& path, int k, const NetGeometry& net);

//! One object's ride along a duo path.
struct CarriedObject {
  core::Vec2 position{core::Vec2::Zero()};  // where it is after the last point
  bool gathered{false};                     // held after the last point
  int caught{-1};                           // the point that last caught it (-1: never)
  int escape{-1};                           // the point that last let it out (-1: none did)
};

//! Carries the object starting at `centre` along `path` (N >= 2 points each). The front of
//! the opening A_L A_R is the side where cross(A_R - A_L, x - A_L) > 0 (left is the robot on
//! the left). Point k catches the object when the quadrilateral of the openings at k - 1 and k
//! holds it and the opening moves forwards there. Held, the object rides behind the opening:
//! the belly of a net of length L hangs sqrt((L/2)^2 - (d/2)^2) behind an opening of width d,
//! and the object rides at 0.8 of that (a chain's belly is round, a cube has a size), at
//! least 2 cm, and within the opening's span, a tenth of it in from either anchor (the chain
//! draws it in). An opening more than 1 mm behind it lets it out where it is: the net has no
//! front to push with.
CarriedObject carry_object(const DuoPath& path, const core::Vec2& centre, const NetGeometry& net);

//! An object the net would not bring to the goal.
struct LostObject {
  std::size_t object;  // index into the scenario's objects
  int caught;          // the point that last caught it, -1 never
  int escape;          // the point that last let it out, -1 none
};

//! The scenario's objects the net of `path` (at net length `net_length`, hanging where the
//! scenario's robot description says) would not bring to the goal, in order.
std::vector<LostObject> objects_not_gathered(const core::Scenario& scenario, const DuoPath& path,
                                             double net_length);
//! The same for a plan's trajectories (none for a plan without two of them each, or with two
//! of different lengths: an error plan).
std::vector<LostObject> objects_not_gathered(const core::Scenario& scenario,
                                             const core::Plan& plan);

}  // namespace duo::planner
