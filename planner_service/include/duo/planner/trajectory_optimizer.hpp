#pragma once
// Stage 3, Algorithm 1 of the paper: N_total alternating half-steps, each optimising one
// robot's interior points with the other robot and both ends fixed, on Ipopt (internal).
// The next half-step starts from the previous one's result (warm start).

#include <functional>
#include <string>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/costs/expansion.hpp"
#include "duo/planner/local_term.hpp"
#include "duo/planner/request.hpp"

namespace duo::planner {

//! Tolerances between the optimiser's hard constraints and plan.md's checks (docs/planner.md).
struct OptimizerMargins {
  double step_length_factor{0.99};  // DeltaL_max shrunk by this (check 2 allows +1 %)
  double step_turn_factor{0.99};
  double heading_tolerance{0.30};     // [rad]; check 8 allows 0.35
  double clearance_extra{0.003};      // robot points keep radius + this [m]; check 4 allows -0.02
  double object_slack{0.01};          // an object closer to an obstacle than a robot needs
                                      // between them (r + size / sqrt 2 + the clearance row) has
                                      // its row moved in by this [m]; check 5 allows 0.02.
                                      // lab-8's object 4 is 0.461 m from an obstacle: room for
                                      // 0.235 + 0.213 and not for 0.245 + 0.213
  double chord_clearance{0.04};       // net chord samples keep this [m] (non-enclosure)
  double chord_sample_spacing{0.04};  // [m]
  double separation{0.005};           // inside [d_min, d_max] [m]
};

struct OptimizerSettings {
  double net_length{1.45};  // d_max [m]
  int iterations{8};        // N_total
  int ipopt_max_iterations{60};
  LinearSolver linear_solver{LinearSolver::kLdlt};
  OptimizerMargins margins;
  void validate() const;  // throws std::invalid_argument naming the field
};

//! Which chord i (1 <= i <= N-2) each circle centre is assigned to for the coverage
//! constraint of a half-step optimising `path` with `other` fixed: the chord that `path`'s
//! robot can make pass over the centre, between the robots, with the least motion (-1 when
//! no chord can, e.g. a net shorter than needed everywhere).
std::vector<int> assign_coverage(const RobotPath& path, const RobotPath& other,
                                 const std::vector<core::Circle>& circles, double separation_max);

struct OptimizerResult {
  DuoPath path;
  int ipopt_iterations{0};
  core::OptimizerSummary summary;  // every half-step's outcome, in order
  bool stopped{false};             // the caller's stop request ended it early
  std::vector<std::string> notes;  // half-steps whose result was refused, and why
  int best_half_step{0};           // which half-step's path was returned (0 = the baseline)
};

//! How far a path is from what the caller wants, compared in order: plan.md's failed checks
//! (0: feasible), then the objects its net would not bring to the goal (sweep.hpp).
struct PathScore {
  double checks{0.0};
  int lost{0};
  auto operator<=>(const PathScore&) const = default;
};

//! Polled and called from inside the solver loop.
struct RunControl {
  std::function<bool()> should_stop;
  std::function<void(int ipopt_iteration, double cost)> on_iteration;
  //! After each half-step, with its outcome (the last entry of the result's summary).
  std::function<void(const core::HalfStepSummary&)> on_half_step;
  //! How far a path is from feasible (plan.md's failed checks, then the objects its net
  //! loses). When set, run() returns the best path it saw, the baseline included, by this
  //! score and then by cost: a half-step that trades one violation for several, or keeps
  //! every check and loses an object, never makes the plan worse.
  std::function<PathScore(const DuoPath&)> infeasibility;
};

class TrajectoryOptimizer {
 public:
  //! The scenario and field must outlive the optimiser. Throws std::invalid_argument.
  TrajectoryOptimizer(const core::Scenario& scenario, const core::DistanceField& field,
                      const OptimizerSettings& settings);

  //! Runs Algorithm 1 from `baseline` (N points each, ends = the scenario's poses).
  OptimizerResult run(const DuoPath& baseline, const RunControl& control) const;

  //! The expansion function for this scenario and net length (Eq. 8 or a baseline).
  const ExpansionCostFunction& expansion() const { return expansion_; }

 private:
  const core::Scenario& scenario_;
  const core::DistanceField& field_;
  OptimizerSettings settings_;
  ExpansionCostFunction expansion_;
};

//! The expansion parameters of a scenario for a net length: d_min of plan.md check 3,
//! d_rest = 2 d_max / pi (the paper's half circle).
ExpansionParams expansion_params(const core::Scenario& scenario, double net_length);

}  // namespace duo::planner
