#pragma once
// Distance cost, the paper's Eq. 4: J_dist(i) = t1 |p_i - p_{i+1}| + t2 |phi_i - phi_{i+1}|.
// Both norms have a kink at zero, where a robot stands still or does not turn; a Newton
// solver needs C2 terms, so the optimiser uses sqrt(s^2 + eps^2) - eps (equal at 0, within
// eps of the exact value everywhere). The reported cost uses the exact formula.

#include "duo/planner/local_term.hpp"

namespace duo::planner {

struct DistanceWeights {
  double t1{300}, t2{10};
  double smoothing{1e-3};  // eps [m] and [rad] of the smoothed norms
};

//! The smoothed step term between points i and i+1 (0 <= i <= N-2).
LocalTerm distance_term(const RobotPath& path, int i, const DistanceWeights& w);

//! Sum over i of the exact Eq. 4 (heading change wrapped into (-pi, pi]).
double distance_cost(const RobotPath& path, const DistanceWeights& w);

}  // namespace duo::planner
