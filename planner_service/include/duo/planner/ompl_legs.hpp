#pragma once
// One leg of the centerline planned with OMPL (the other leg planner beside centerline.cpp's
// grid Dijkstra): RRT* in a Dubins state space, so the leg never turns tighter than
// `turning_radius` and its heading is continuous, valid where the distance field gives the
// minimum clearance, its cost the grid's (length times the clearance penalty), then
// simplified and B-spline smoothed by OMPL's PathSimplifier.
//
// Reproducible: the planner samples OMPL's Halton sequence (no random numbers), stops after a
// fixed number of iterations, and the random numbers OMPL still draws (RRT*'s goal bias, the
// simplifier's shortcuts) come from generators seeded from `seed` through ompl::RNG::setSeed
// under one process-wide lock, so the same leg gives the same path in any process and under
// any concurrency. The time limit is only a safety bound: a leg that reaches it is logged as
// not reproducible.

#include <string>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/geometry.hpp"

namespace duo::planner {

struct OmplLegOptions {
  double turning_radius{0.4};        // smallest radius of the centerline's turns [m]
  double clearance_min{0.21};        // a state is valid with at least this clearance [m]
  double clearance_preferred{0.42};  // below this, the path costs more (as the grid's)
  double clearance_penalty{4.0};     // cost multiplier slope per unit of missing clearance
  int iterations{1000};              // RRT* iterations per leg (the deterministic stop)
  double time_limit_s{20.0};         // safety bound per leg [s]
  unsigned seed{1};                  // OMPL's random numbers (>= 1)
  double range{0.6};                 // longest RRT* extension [m]
  double goal_tolerance{0.02};       // the leg ends this close to its target [m]
  double spacing{0.02};              // of the returned poses [m]
  void validate() const;             // throws std::invalid_argument naming the field
};

struct OmplLeg {
  std::vector<core::Pose2> poses;  // from `from` to within goal_tolerance of `to`
  double length{0.0};              // [m]
  double cost{0.0};                // the objective: integral of the clearance penalty [m]
  int iterations{0};               // RRT* iterations used
};

//! Plans from `from` to `to`, leaving and arriving along their headings. `leg` names the leg
//! for the error ("circle 2 to the goal midpoint"). Throws NoPathError (centerline.hpp) naming
//! it when no path is found.
OmplLeg plan_ompl_leg(const core::DistanceField& field, const core::Pose2& from,
                      const core::Pose2& to, const std::string& leg, const OmplLegOptions& options);

}  // namespace duo::planner
