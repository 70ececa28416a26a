#pragma once
// Stage 2, the baseline trajectory of the paper's Sec. II-B (Eqs. 1-3, Fig. 3).
//
// A centerline point in C_free gets the two robots at +-l along its normal (Eq. 1; + is the
// left robot, +90 degrees from the heading, as scenario.md says). A point whose normal line
// crosses a circle it is near (C_circle) gets the two outer of four candidates: the two
// intersections of the normal line with the circle (Eqs. 2-3, padded outward slightly so the
// robots start just outside the circle) and the two points of Eq. 1. The normal line is
// written parametrically, c + s n, rather than as y = kx + b, which fails at k = infinity.
// The offsets are then dilated along the path (see offset_slope) so the duo widens before a
// circle and narrows after it instead of jumping sideways in one step.

#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner {

struct BaselineOptions {
  double half_separation_start{0.3};  // l at the start [m]; l blends linearly to the goal's
  double half_separation_goal{0.3};
  double circle_pad{0.02};     // robots placed this far outside a circle [m]
  double separation_max{1e9};  // wider spans are narrowed about their middle [m]
  double offset_slope{0.5};    // how fast an offset may change along the centerline [m/m]
  void validate() const;       // throws std::invalid_argument naming the field
};

//! The two outer candidates for one centerline pose: signed offsets along the normal
//! (left >= right) from the pose. Exposed for tests of Fig. 3.
struct BaselineOffsets {
  double left{0.0};
  double right{0.0};
  bool on_circle{false};  // the point is in C_circle
};
BaselineOffsets baseline_offsets(const core::Pose2& c, double l,
                                 const std::vector<core::Circle>& circles, double pad);

//! Baseline trajectories for every centerline pose. Headings equal the centerline's.
DuoPath build_baseline(const std::vector<core::Pose2>& centerline,
                       const std::vector<core::Circle>& circles, const BaselineOptions& options);

}  // namespace duo::planner
