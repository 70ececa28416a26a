#pragma once
// Stage 2, the robots' offsets from the centerline, chosen by dynamic programming.
//
// Eqs. 1-3 place the robots at fixed rules: +-l in C_free (Eq. 1), the two outer candidates
// where the normal line cuts a circle (Eqs. 2-3). Applied point by point they can put a robot
// on an obstacle or on another circle, or make it jump sideways. Here the same rules become
// the preference and the requirement of one search over the whole path:
//
// - preference (Eq. 1): left offset +l, right offset -l, l blending from the start's half
//   separation to the goal's;
// - requirement (Eqs. 2-3): at each circle's closest approach (the stages whose normal
//   lines bracket its centre) the chord spans the centre, with both robots outside the
//   circle: at least the outer candidates. Everywhere else the robots stay outside every
//   circle, so a chord that spans one keeps going round it until the circle is behind;
// - feasibility: each robot's point keeps the clearance from obstacles and stays outside
//   every circle, the chord between the robots is free of obstacles, and the separation
//   stays in its band;
// - smoothness: each offset moves by at most 12 bins from one stage to the next, at a cost
//   quadratic in the move (one bin per stage is the nominal `slope`).
//
// Offsets live on a grid of `bin` metres, stages every bin / slope metres of centerline; the
// search is exact on that grid. A circle whose requirement cannot be met (a robot would have
// to stand on an obstacle to span it) is dropped from the requirements and reported in
// `unspanned` (cover_detour.hpp deals with it). Where the duo cannot get through at all, a
// few stages are relaxed (counted in `relaxed_spots`) and the optimiser repairs them.
#include <optional>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/geometry.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner {

struct OffsetProfileOptions {
  double bin{0.02};                   // offset resolution [m]
  double slope{0.5};                  // largest |d offset / d arc length|
  double reach{1.6};                  // offsets are searched within +-reach of the centerline [m]
  double separation_min{0.47};        // [m]
  double separation_max{1.3};         // [m]
  double robot_clearance{0.22};       // distance field at each robot's point, at least [m]
  double chord_clearance{0.04};       // distance field along the chord, at least [m]
  double circle_pad{0.02};            // robots keep this far outside each circle [m]
  double half_separation_start{0.3};  // l of Eq. 1 at the start [m]
  double half_separation_goal{0.3};   // ... and at the goal
  double move_weight{0.05};           // cost of one bin of offset change, against the preference
  double hold_ends{0.3};   // the offsets stay the start's (goal's) this far from the ends [m]
  double smoothing{0.15};  // the grid's staircase is averaged over +-this arc [m]
  void validate() const;   // throws std::invalid_argument naming the field
};

struct OffsetProfile {
  std::vector<double> left;    // signed offset along the normal (+90 degrees), per pose [m]
  std::vector<double> right;   // likewise; left[i] > right[i]
  std::vector<int> unspanned;  // circles whose span requirement was dropped
  int relaxed_spots{0};        // places where a robot or the chord had to be let onto something
};

//! Offsets for every pose of `centerline` (any spacing; headings are the tangent). Returns
//! nullopt only when 20 rounds of relaxing did not get the search through.
std::optional<OffsetProfile> plan_offsets(const std::vector<core::Pose2>& centerline,
                                          const core::DistanceField& field,
                                          const std::vector<core::Circle>& circles,
                                          const OffsetProfileOptions& options);

//! A robot's heading on a fine path is the direction of its motion over this distance [m]:
//! over 1 cm steps the offsets' rounding would make it jitter.
inline constexpr double kHeadingLookahead = 0.03;

//! The robots at `profile`'s offsets along each pose's normal, with headings from their
//! own motion (set_headings_from_motion, over 3 cm). A point the smoothing left inside a
//! circle is pushed radially out to its rim.
DuoPath place_robots(const std::vector<core::Pose2>& centerline,
                     const std::vector<core::Circle>& circles, const OffsetProfile& profile,
                     double start_left_phi, double start_right_phi, double end_left_phi,
                     double end_right_phi);

//! Sets each point's heading to the direction of the robot's motion from it to the first
//! point at least `lookahead` metres ahead, or its reverse (backing up is allowed): the
//! choice of the two along the path takes the least turning from `start_phi` (point 0's
//! heading) to `end_phi`, with a small charge per metre driven backwards. Points with no
//! motion ahead keep the last heading. Headings come out unwrapped.
void set_headings_from_motion(RobotPath& path, double start_phi, double end_phi, double lookahead);

}  // namespace duo::planner
