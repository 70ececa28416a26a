#include "duo/planner/sweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "duo/core/feasibility.hpp"
#include "duo/planner/plan_path.hpp"

namespace duo::planner {
namespace {

double cross(const core::Vec2& a, const core::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The opening lets the object out from 1 mm behind it, so rounding never decides.
constexpr double kEscapeDistance = 1e-3;  // [m]
// How deep a held object rides, as a share of the belly's depth (a chain's belly is rounder
// than a V, and a cube keeps its centre off the chain by half its size), and at least this.
constexpr double kBellyShare = 0.8;
constexpr double kMinDepth = 0.02;  // [m]
// A held object stays within the opening's span, this far in from either anchor (a share of
// the span): the chain hangs from the anchors and draws it in as it tightens. Without it the
// model let paper-sim's objects out in turns where they rode beside an anchor and the
// simulated chain kept all 13 (6 of 13 final states wrong, against 13 of 13 right with it).
constexpr double kSpanMargin = 0.1;

core::Vec2 anchor(const State& s, double back) {
  return s.head<2>() + back * core::Vec2(std::cos(s[2]), std::sin(s[2]));
}

}  // namespace

std::pair<core::Vec2, core::Vec2> net_opening(const DuoPath& path, int k, const NetGeometry& net) {
  const auto i = static_cast<std::size_t>(k);
  return {anchor(path.left[i], net.anchor_back), anchor(path.right[i], net.anchor_back)};
}

CarriedObject carry_object(const DuoPath& path, const core::Vec2& centre, const NetGeometry& net) {
  const int n = static_cast<int>(path.left.size());
  std::vector<std::pair<core::Vec2, core::Vec2>> opening;
  opening.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) opening.push_back(net_opening(path, k, net));
  const auto mid = [&](int k) {
    const auto& [L, R] = opening[static_cast<std::size_t>(std::clamp(k, 0, n - 1))];
    return core::Vec2(0.5 * (L + R));
  };

  CarriedObject out;
  core::Vec2 p = centre;
  bool held = false;
  for (int k = 0; k < n; ++k) {
    const auto& [L, R] = opening[static_cast<std::size_t>(k)];
    const core::Vec2 chord = R - L;
    const double d = chord.norm();
    if (d < 1e-9) continue;  // the anchors on each other: no opening
    if (!held) {
      if (k == 0) continue;
      const auto& [L0, R0] = opening[static_cast<std::size_t>(k - 1)];
      const bool forwards = cross(chord, mid(k + 1) - mid(k - 1)) > 0.0;
      if (forwards && core::in_convex_hull(p, {L0, L, R, R0})) {
        held = true;
        out.caught = k;
      }
      continue;
    }
    const core::Vec2 front = core::Vec2(-chord.y(), chord.x()) / d;
    const double ahead = front.dot(p - L);
    if (ahead > kEscapeDistance) {
      held = false;  // out of the net, left where it is
      out.escape = k;
      continue;
    }
    // Held: a belly shallower than the object's place pulls it along.
    const double sag_sq = 0.25 * (net.length * net.length - d * d);
    const double depth = std::max(kBellyShare * std::sqrt(std::max(sag_sq, 0.0)), kMinDepth);
    if (-ahead > depth) p += (-ahead - depth) * front;
    const double along = (p - L).dot(chord) / (d * d);
    p += (std::clamp(along, kSpanMargin, 1.0 - kSpanMargin) - along) * chord;
  }
  out.gathered = held;
  out.position = p;
  return out;
}

std::vector<LostObject> objects_not_gathered(const core::Scenario& scenario, const DuoPath& path,
                                             double net_length) {
  const NetGeometry net{net_length, scenario.net_anchor_back};
  std::vector<LostObject> out;
  for (std::size_t j = 0; j < scenario.objects.size(); ++j) {
    const CarriedObject carried = carry_object(path, scenario.objects[j].position, net);
    if (!carried.gathered) out.push_back({j, carried.caught, carried.escape});
  }
  return out;
}

std::vector<LostObject> objects_not_gathered(const core::Scenario& scenario,
                                             const core::Plan& plan) {
  // An error plan has no trajectories, so nothing to judge.
  if (plan.left.size() < 2 || plan.left.size() != plan.right.size()) return {};
  return objects_not_gathered(scenario, path_of(plan), plan.net_length);
}

}  // namespace duo::planner
