#pragma once
// The planner's stages for one net length, each a function of its inputs alone (internal),
// so each can be run and tested by itself (tests/planner_service/test_stages.cpp):
//
//   1. centerline            the path through the circles (centerline.hpp)
//   2. baseline              both robots placed on it (offsets and cover detours, Eqs. 1-3
//                            where no offset profile exists, their own headings), N chosen,
//                            and the N points timed along the duo's progress (retime.hpp)
//   3. optimize              Algorithm 1 (trajectory_optimizer.hpp)
//   4. check                 the plan of plan.md assembled and checked (core::check_plan)
//
// planner.cpp runs them in order, times each under its own name and reports progress.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/centerline.hpp"
#include "duo/planner/local_term.hpp"
#include "duo/planner/request.hpp"
#include "duo/planner/trajectory_optimizer.hpp"
#include "length_context.hpp"

namespace duo::planner::internal {

//! A stage failed in a way that leaves no plan to show: the plan's status is error, its
//! message names the stage ("baseline: the path needs N = 2400 points, ...") and `failure`
//! says why for the caller.
class StageError : public std::runtime_error {
 public:
  StageError(Stage s, PlanFailure failure, const std::string& what)
      : std::runtime_error(std::string(to_string(s)) + ": " + what), stage_(s), failure_(failure) {}
  Stage stage() const { return stage_; }
  PlanFailure failure() const { return failure_; }

 private:
  Stage stage_;
  PlanFailure failure_;
};

//! What every stage reads: the scenario and its distance field, both outliving the call.
struct StageInputs {
  const core::Scenario& scenario;
  const core::DistanceField& field;
};

//! Stage 1. Throws NoPathError naming the leg.
Centerline centerline_stage(const StageInputs& in, const LengthContext& c);

//! Stage 2's result: both robots on the 1 cm resampling of the centerline, and where the
//! plan's N points sit on it.
struct Route {
  DuoPath fine;                   // both robots on the 1 cm resampling
  std::vector<double> picks;      // the N points, as fractional indices into `fine`
  std::vector<std::size_t> keep;  // fine points that must be points of the plan (detour tips)
};

//! Stage 2, up to the N points: places the duo on `centerline` and times N points along it
//! (the scenario's N, or enough for the path; more than `max_N` throws StageError).
Route place_stage(const StageInputs& in, const LengthContext& c, const Centerline& centerline,
                  int max_N);

//! Stage 2's last step: the N points of both robots, their ends exactly the scenario's poses,
//! headings unwrapped along each path.
DuoPath baseline_stage(const StageInputs& in, const Route& route);

//! Stage 3: Algorithm 1 from the baseline. `control` may stop it early (result.stopped).
OptimizerResult optimize_stage(const StageInputs& in, const LengthContext& c,
                               const DuoPath& baseline, const RunControl& control);

//! Stage 4: the plan of plan.md for `path` at this length (costs, the optimiser's report,
//! checks; status ok when every check passes, else infeasible with a message naming the first
//! failed check and `first_note`, the first half-step Ipopt could not solve, if any).
core::Plan check_stage(const StageInputs& in, const LengthContext& c, const DuoPath& path,
                       const core::OptimizerSummary& optimizer, const std::string& first_note);

//! How far a path is from feasible at this length: plan.md's failed checks, an object left
//! behind (check 6) weighing as much as a hundred others; then the objects its net would not
//! bring to the goal (sweep.hpp: check 6 passes a chord that touches a centre and backs off;
//! the net, hanging behind the robots, gathers nothing there).
PathScore path_infeasibility(const StageInputs& in, const LengthContext& c, const DuoPath& path);
double infeasibility(const std::vector<core::Violation>& violations);

//! A robot path as plan.md's trajectory: times i * step_time, headings wrapped.
core::Trajectory to_trajectory(const RobotPath& p, double step_time);

}  // namespace duo::planner::internal
