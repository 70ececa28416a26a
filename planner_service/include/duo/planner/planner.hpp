#pragma once
// The planner's entry point: scenario in, a plan of ../shared/spec/plan.md out, run through
// core::check_plan. Problem (core::Scenario) / planner (this) / checker (core) stay apart.
//
// Stages: centerline -> baseline -> Algorithm 1 (for each net length tried) -> check. The
// result's status is ok only when every check passes; infeasible when the planner ran and
// its best attempt fails a check (the violations say which); error when the request could
// not be planned at all (a leg with no path, a limit, cancellation), with a message naming
// the stage. plan() never throws; it is thread-safe and deterministic: the same scenario
// gives the same plan, in any process, whatever else runs concurrently.

#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/request.hpp"

namespace duo::planner {

//! A plan and, for an error plan, why (PlanFailure::kNone otherwise).
struct PlanOutcome {
  core::Plan plan;
  PlanFailure failure{PlanFailure::kNone};
};

class Planner {
 public:
  explicit Planner(PlanRequestOptions options = {});
  //! Plans one scenario (already validated by core). Never throws.
  core::Plan plan(const core::Scenario& scenario) const;
  //! The same, with the failure typed. Never throws.
  PlanOutcome run(const core::Scenario& scenario) const;

 private:
  PlanRequestOptions options_;
};

//! Shorthand for Planner(options).plan(scenario).
core::Plan plan(const core::Scenario& scenario, const PlanRequestOptions& options = {});

//! N for `planner.N: auto`: enough points that the baseline's longest robot path and its
//! heading changes need at most 70 % of step_length_max and step_turn_max per step.
int auto_point_count(const core::Scenario& scenario, double centerline_length_m,
                     double robot_path_length_m, double total_turn_rad);

}  // namespace duo::planner
