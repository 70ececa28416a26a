#pragma once
// Where the net's links lie at the start: folded in a zig-zag just behind the robots, so that
// any slack fits within one link's depth of the line between the two anchor points.

#include <vector>

#include "duo/core/geometry.hpp"

namespace duo::sim {

//! The links + 1 joint points of a chain from `left_anchor` to `right_anchor`, consecutive
//! points exactly `link_length` apart, every point at most `link_length` from the anchor line
//! on the side `backward` points to. Throws std::invalid_argument when the anchors are farther
//! apart than links * link_length (the net cannot reach) or the chain cannot be folded.
std::vector<core::Vec2> lay_out_net(const core::Vec2& left_anchor, const core::Vec2& right_anchor,
                                    const core::Vec2& backward, int links, double link_length);

//! The most links a simulated net may have (100 m of the default 10 cm links): past it the
//! physics step alone takes longer than real time, and the net is a typo (docs/simulator.md).
inline constexpr int kMaxNetLinks = 1000;

//! Number of links for a net of `length`: round(length / nominal), at least 1. Throws
//! std::invalid_argument beyond kMaxNetLinks, naming the length and the link length.
int net_link_count(double length, double nominal_link_length);

}  // namespace duo::sim
