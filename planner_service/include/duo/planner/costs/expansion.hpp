#pragma once
// Expansion cost, the paper's Eq. 8 (the U-shape), and the two baselines of Sec. IV-C.
//
// As printed, Eq. 8's second branch, k_d2 (d - d_rest)^2 - (d - d_rest)^2 / (d - d_max)^2,
// falls to minus infinity as d -> d_max, rewarding a taut net. Its intent is a U: so the
// sign of the second part is flipped, making it a barrier that grows toward d_max. The
// first branch, k_d1 tan^2(gamma1 d + gamma2), already grows toward d_min. Both barriers are
// continued past d_min + delta and d_max - delta by their second-order Taylor expansion, so
// the function is finite and C2-continuous outside the band while Ipopt explores; the band
// itself is a hard separation constraint. The K3 branch outside [d_min, d_max] is reported
// but never optimised (it is flat: no gradient).
//
// Baseline 1 (`none`): no expansion cost at all, and only the collision bound d >= 2 r.
// Baseline 2 (`fixed`): d held at d_rest by a stiff quadratic K3 (d - d_rest)^2, inside the
// band [d_min, d_max] (the ends are fixed at the scenario's separation, so an equality
// constraint would be infeasible there).

#include "duo/core/scenario.hpp"
#include "duo/planner/local_term.hpp"
#include "duo/planner/radial.hpp"

namespace duo::planner {

struct ExpansionParams {
  core::ExpansionCost mode{core::ExpansionCost::kUShape};
  double d_min{0.42}, d_rest{0.923}, d_max{1.45};  // [m]
  double kd1{20}, kd2{15}, K3{1e7};
  double robot_radius{0.21};
};

class ExpansionCostFunction {
 public:
  explicit ExpansionCostFunction(const ExpansionParams& p);

  //! The optimised function of the separation d and its first two derivatives.
  Scalar1 smooth(double d) const;
  //! The reported value: Eq. 8 with the sign fix, K3 outside [d_min, d_max].
  double reported(double d) const;
  //! Separation bounds the optimiser enforces as a hard constraint [m] (upper may be +inf).
  double lower_bound() const;
  double upper_bound() const;

  //! The term for point i of `path` against the fixed `other` path (a one-point term).
  LocalTerm term(const RobotPath& path, const RobotPath& other, int i) const;

  const ExpansionParams& params() const { return p_; }

 private:
  Scalar1 u_shape_raw(double d) const;  // the two barrier branches, unguarded
  ExpansionParams p_;
  double gamma1_{0.0};
  double lo_guard_{0.0}, hi_guard_{0.0};  // where the Taylor continuations start
  Scalar1 at_lo_guard_, at_hi_guard_;
};

//! Sum over i of the reported J_e(i) between two paths.
double expansion_cost(const ExpansionCostFunction& f, const RobotPath& a, const RobotPath& b);

}  // namespace duo::planner
