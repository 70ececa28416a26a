#pragma once
// Stage 2, for the circles the offsets could not span: a detour of both robots.
//
// Some circles cannot be spanned by robots at offsets either side of a forward-running
// centerline: lab-8's object 3 sits 0.36 m below an obstacle that touches the wall, so no
// robot passes between them and none passes north of the obstacle. The chord can still pass
// over its centre if one robot (the coverer) drives into the pocket beyond the circle, to a
// cover point P just outside it, while the other (the partner) moves to a point W on the
// line from P through the centre, within the net; then both drive back to where they left
// their paths (backing out where that is shorter) and the mission goes on.
//
// The search tries cover points all round the circle, partner points along each line, both
// robots as the coverer and every point of the path as the place to leave it, and keeps the
// detour with the least driving. Each robot's way there is a grid path (8-connected, the
// map's cells) that keeps the clearance from obstacles and stays out of every circle,
// shortened by line of sight.
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner {

struct CoverDetourOptions {
  double robot_clearance{0.215};  // robots keep this from obstacles [m]
  double circle_pad{0.01};        // P and W this far outside the circle [m]
  double separation_min{0.45};    // |P - W| within this band [m]
  double separation_max{1.42};
  double chord_clearance{0.06};  // the chord P-W keeps this from obstacles [m]
  int directions{36};            // cover points tried round the circle
  int partner_steps{6};          // partner points tried along each line
  void validate() const;         // throws std::invalid_argument naming the field
};

struct CoverDetours {
  std::vector<int> missed;        // circles no detour could reach
  std::vector<std::size_t> tips;  // indices into the new path where a chord spans a circle
};

//! Inserts a detour into `fine` (both robots on a dense path, headings ignored) for each of
//! `circles_to_cover` (indices into `circles`). The retiming must keep the tips as points.
CoverDetours insert_cover_detours(DuoPath& fine, const std::vector<int>& circles_to_cover,
                                  const std::vector<core::Circle>& circles,
                                  const core::DistanceField& field,
                                  const CoverDetourOptions& options);

}  // namespace duo::planner
