#pragma once
// The "object inside the net" test: the region the net encloses is the polygon of the net's
// points closed by the straight line between the two robots' anchor points.

#include <vector>

#include "duo/core/geometry.hpp"

namespace duo::sim {

//! Even-odd rule: true when `p` lies strictly inside the closed polygon `ring` (the last point
//! joins the first). Works for the non-convex, even self-crossing shapes a dragged net takes.
bool point_in_polygon(const std::vector<core::Vec2>& ring, const core::Vec2& p);

}  // namespace duo::sim
