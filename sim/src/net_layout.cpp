#include "duo/sim/net_layout.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "duo/common/input.hpp"

namespace duo::sim {

int net_link_count(double length, double nominal_link_length) {
  if (!(length > 0.0) || !(nominal_link_length > 0.0)) {
    throw std::invalid_argument("net length and link length must be positive");
  }
  const double links = std::round(length / nominal_link_length + 1e-9);
  if (!(links <= kMaxNetLinks)) {
    throw std::invalid_argument("a net of " + input::number(length) + " m in links of " +
                                input::number(nominal_link_length) +
                                " m (physics.net.link_length) " + "would have " +
                                input::number(links) + " links, more than the " +
                                std::to_string(kMaxNetLinks) + " the simulator holds");
  }
  return std::max(1, static_cast<int>(links));
}

std::vector<core::Vec2> lay_out_net(const core::Vec2& left_anchor, const core::Vec2& right_anchor,
                                    const core::Vec2& backward, int links, double link_length) {
  if (links < 1 || !(link_length > 0.0)) {
    throw std::invalid_argument("a net needs at least one link of positive length");
  }
  const core::Vec2 chord = right_anchor - left_anchor;
  const double c = chord.norm();
  const double span = links * link_length;
  if (c > span * (1.0 + 1e-9)) {
    throw std::invalid_argument("the robots' anchor points are " + input::number(c) +
                                " m apart, more than the net's length " + input::number(span) +
                                " m");
  }
  if (c < 1e-9) throw std::invalid_argument("the robots' anchor points coincide");
  const core::Vec2 u = chord / c;
  // The fold goes to the side of the chord that `backward` points to.
  core::Vec2 w(-u.y(), u.x());
  if (w.dot(backward) < 0.0) w = -w;

  // A zig-zag returns to the chord after an even number of links. With an odd count one link
  // runs parallel to the chord (it needs c >= link_length), the rest fold.
  const bool odd = links % 2 == 1;
  const int folded = odd ? links - 1 : links;
  const double flat = odd ? link_length : 0.0;
  if (odd && c < link_length - 1e-12) {
    if (links == 1) {
      throw std::invalid_argument("a one-link net must span its anchors exactly");
    }
    throw std::invalid_argument(
        "the anchor points are closer than one link: cannot fold an odd "
        "number of links");
  }
  const double advance = folded > 0 ? std::max(0.0, (c - flat) / folded) : 0.0;
  const double depth = std::sqrt(std::max(0.0, link_length * link_length - advance * advance));

  std::vector<core::Vec2> points;
  points.reserve(links + 1);
  core::Vec2 p = left_anchor;
  points.push_back(p);
  const int flat_index = folded / 2;  // the flat link sits in the middle
  bool down = true;                   // next folded link goes away from the chord
  for (int k = 0; k < links; ++k) {
    if (odd && k == flat_index) {
      p += flat * u;
    } else {
      p += advance * u + (down ? depth : -depth) * w;
      down = !down;
    }
    points.push_back(p);
  }
  points.back() = right_anchor;  // removes rounding; the error is below 1e-12 m
  return points;
}

}  // namespace duo::sim
