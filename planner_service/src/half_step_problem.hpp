#pragma once
// One half-step of Algorithm 1 as a nonlinear program, without any solver types: the
// interior points of one robot's path are the variables (x, y, phi per point), the other
// robot is fixed, and the end points are fixed. Costs are Eqs. 4, 6, 8, 9 (Eq. 10 with the
// weights a1..a4); constraints are Eq. 11, clearance (for Eq. 5), separation, objects not
// run over, coverage, non-enclosure and heading. The Ipopt adapter only forwards to this.

#include <utility>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/costs/distance.hpp"
#include "duo/planner/costs/expansion.hpp"
#include "duo/planner/costs/smoothness.hpp"
#include "duo/planner/local_term.hpp"

namespace duo::planner::internal {

//! Everything a half-step needs besides the two paths. Built once per Algorithm 1 run.
struct HalfStepSettings {
  const core::DistanceField* field{nullptr};
  std::vector<core::Circle> circles;
  std::vector<core::ObjectSpec> objects;
  core::Weights weights;
  SmoothnessWeights smoothness;
  DistanceWeights distance;
  ExpansionParams expansion;
  double step_length_max{0.05};  // already shrunk by the planner's safety factor
  double step_turn_max{0.1};
  double sin_heading_tolerance{0.29};
  double clearance_min{0.22};         // robot points vs the field [m]
  double chord_clearance_min{0.04};   // net chord samples vs the field [m]
  double chord_sample_spacing{0.04};  // [m]
  double object_clearance{0.245};     // robot point vs object centre, before the object's size
  std::vector<double> object_slack;   // per object, subtracted from that (empty: none)
  // Objects as hard constraints too (plan.md check 5), besides Eq. 6's K2 potential (which
  // alone lets the coverage rows drag a robot onto an object).
  bool hard_object_clearance{true};
  double separation_margin{0.005};       // [m] inside the band of the expansion function
  double active_distance{0.35};          // pairs and samples farther than this start inactive [m]
  double coverage_line_tolerance{1e-5};  // |cross| [m^2]: the centre within ~2e-5 m of its chord
  double coverage_span_min{0.02};        // [m^2] the centre well between the two robots
  // Early half-steps hold the centre on its chord by a penalty (weight * cross^2) instead of
  // the hard row, so a chord the fixed robot cannot yet serve does not force a jump.
  bool coverage_hard{true};
  double coverage_weight{1e5};
  // Each constraint row's share of the Lagrangian Hessian, lambda_r * Hess g_r, replaced by
  // its nearest positive semidefinite matrix (docs/planner.md, "Convexified constraint
  // curvature"); the objective's Hessian stays exact. Off only to test the exact one.
  bool convexify_constraint_hessians{true};
};

class HalfStepProblem {
 public:
  enum class Kind { kStep, kTurn, kHeading, kClearance, kSeparation, kObject, kCoverage, kChord };
  struct Row {
    Kind kind;
    int i;
    double lo, hi;
    int edge{0};                           // coverage: which part (see coverage_term)
    double tau{0};                         // chord
    core::Vec2 point{core::Vec2::Zero()};  // object or circle centre
  };

  //! `path` is optimised (its first and last points stay fixed), `other` is fixed.
  //! Coverage: `assignment[j]` is the quadrilateral index for circle j (-1: none).
  HalfStepProblem(RobotPath path, RobotPath other, bool path_is_left, const HalfStepSettings& s,
                  const std::vector<int>& assignment);

  int num_variables() const { return 3 * (n_ - 2); }
  int num_constraints() const { return static_cast<int>(rows_.size()); }
  const std::vector<Row>& rows() const { return rows_; }

  void set_variables(const double* x);
  void get_variables(double* x) const;
  const RobotPath& path() const { return path_; }
  const RobotPath& other() const { return other_; }

  double objective() const;
  void objective_gradient(double* grad) const;
  void constraint_values(double* g) const;
  void constraint_bounds(double* lo, double* hi) const;

  int jacobian_nonzeros() const { return static_cast<int>(jac_rows_.size()); }
  void jacobian_structure(int* rows, int* cols) const;
  void jacobian_values(double* values) const;

  //! Lower triangle of obj_factor * Hess f + sum lambda_k Hess g_k, in a fixed band pattern,
  //! each row's term convexified when the settings say so.
  int hessian_nonzeros() const { return hess_nnz_; }
  void hessian_structure(int* rows, int* cols) const;
  void hessian_values(double obj_factor, const double* lambda, double* values) const;

  //! Adds rows for clearances, separations, object pairs and chord samples that are
  //! violated now but were inactive (rows start active only within active_distance).
  //! Returns how many rows were added (0: the active sets covered everything).
  int activate_violated();

  //! The largest constraint violation at the current point [constraint units].
  double max_violation() const;
  //! The most violated row (index, amount), or (-1, 0) when every row holds.
  std::pair<int, double> worst_row() const;

 private:
  LocalTerm evaluate(const Row& r) const;
  // The row's value alone: line searches ask for values at most trial points, and the rows
  // that read the distance field then skip its gradient and finite-difference Hessian.
  double value(const Row& r) const;
  template <typename F>
  void for_each_cost_term(F&& f) const;
  void add_active_rows(bool only_violated, int* added);
  void build_structure();
  int var_of(int point, int component) const;  // -1 for a fixed point
  int hess_pos(int r, int c) const;
  void scatter_hessian(const LocalTerm& t, double weight, double* values) const;
  void scatter_convexified(const LocalTerm& t, double weight, double* values) const;

  RobotPath path_, other_;
  bool path_is_left_;
  const HalfStepSettings& s_;
  ExpansionCostFunction expansion_;
  int n_;
  std::vector<Row> rows_;
  double sep_lo_{0.0}, sep_hi_{0.0};
  std::vector<bool> clearance_active_, separation_active_;  // [point]
  std::vector<std::vector<bool>> object_active_;            // [point][object]
  std::vector<std::vector<bool>> chord_active_;             // [point][sample]
  std::vector<int> chord_samples_;                          // samples per chord (at construction)
  std::vector<std::pair<int, core::Vec2>> soft_coverage_;   // (chord, centre) when elastic
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> jac_row_begin_;  // first Jacobian entry of each row
  std::vector<int> hess_row_begin_;
  int hess_nnz_{0};
};

const char* to_string(HalfStepProblem::Kind k);

}  // namespace duo::planner::internal
