#pragma once
// A plan, as ../shared/spec/plan.md defines it.

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "duo/common/enum_table.hpp"

namespace duo::core {

//! One point of a time-stamped trajectory [s, m, m, rad].
struct TrajectoryPoint {
  double t{0}, x{0}, y{0}, phi{0};
  bool operator==(const TrajectoryPoint&) const = default;
};
using Trajectory = std::vector<TrajectoryPoint>;

enum class PlanStatus { kOk, kInfeasible, kError };
constexpr auto enum_table(PlanStatus) {
  using S = PlanStatus;
  return std::array<std::pair<S, const char*>, 3>{
      {{S::kOk, "ok"}, {S::kInfeasible, "infeasible"}, {S::kError, "error"}}};
}
static_assert(enum_table_complete(enum_table(PlanStatus{}), PlanStatus::kError));
const char* to_string(PlanStatus s);  // "ok" | "infeasible" | "error"
//! The status a plan file's or PlanTask reply's `status` names; nullopt for any other string.
std::optional<PlanStatus> parse_plan_status(std::string_view text);
//! Exit status of `duo plan` for a status: 0, 1, 2.
int exit_code(PlanStatus s);

//! The terms of Eq. 10 for a plan, each summed over both robots, weighted.
struct CostTerms {
  double total{0}, smooth{0}, dist{0}, obs{0}, expansion{0};
  bool operator==(const CostTerms&) const = default;
};

//! What the optimiser's solver made of one half-step of Algorithm 1 (an extension of plan.md,
//! docs/planner.md "What the optimiser reports"): the robot it moved, Ipopt's status, and its
//! last iterate's infeasibilities.
struct HalfStepSummary {
  std::string robot;               // "left" | "right"
  std::string status;              // Ipopt's return status, in words ("solved", ...)
  bool converged{false};           // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations{0};               // Ipopt iterations, every activation round together
  double primal_infeasibility{0};  // largest constraint violation, unscaled
  double dual_infeasibility{0};    // Ipopt's scaled dual infeasibility
  bool accepted{false};            // its path was kept for the next half-step
  bool operator==(const HalfStepSummary&) const = default;
};

//! Every half-step of the returned plan's optimisation, in order.
struct OptimizerSummary {
  std::vector<HalfStepSummary> half_steps;
  int converged() const;
  int iterations() const;
  bool operator==(const OptimizerSummary&) const = default;
};

struct NetSearchEntry {
  double net_length{0};
  double total{0};
  double dist{0};
  bool feasible{false};  // an extension of plan.md: whether that length gave an ok plan
  bool operator==(const NetSearchEntry&) const = default;
};

struct Timing {
  double total{0}, centerline{0}, baseline{0}, optimize{0};
  bool operator==(const Timing&) const = default;
};

//! The eight checks of plan.md "What makes a plan feasible", with their numbers there.
enum class FeasibilityCheck {
  kEnds = 1,
  kSteps,
  kSeparation,
  kClearance,
  kObjects,
  kGathering,
  kEnclosure,
  kHeading
};
//! Row i is check i + 1, named as in plan.md.
constexpr auto enum_table(FeasibilityCheck) {
  using C = FeasibilityCheck;
  return std::array<std::pair<C, const char*>, 8>{{{C::kEnds, "ends"},
                                                   {C::kSteps, "steps"},
                                                   {C::kSeparation, "separation"},
                                                   {C::kClearance, "clearance"},
                                                   {C::kObjects, "objects"},
                                                   {C::kGathering, "gathering"},
                                                   {C::kEnclosure, "enclosure"},
                                                   {C::kHeading, "heading"}}};
}
static_assert(enum_table_complete(enum_table(FeasibilityCheck::kEnds), FeasibilityCheck::kHeading));
//! A violation's `name` in a plan file: "ends", "steps", "separation", "clearance",
//! "objects", "gathering", "enclosure", "heading".
const char* to_string(FeasibilityCheck c);
//! A violation's `check` in a plan file: 1..8.
int check_number(FeasibilityCheck c);
//! The check of a name or a number; nullopt for any other.
std::optional<FeasibilityCheck> parse_feasibility_check(std::string_view name);
std::optional<FeasibilityCheck> feasibility_check_from_number(int number);

//! One failed feasibility check (plan.md "What makes a plan feasible"). The file's `check`
//! and `name` are both the check's: check_number(check) and to_string(check).
struct Violation {
  FeasibilityCheck check{FeasibilityCheck::kEnds};
  std::optional<std::string> robot;  // "left" | "right" where it applies
  int index{-1};                     // point, step or object index; -1 when none applies
  std::string detail;
  bool operator==(const Violation&) const = default;
};

struct Plan {
  std::string scenario;
  PlanStatus status{PlanStatus::kError};
  std::string message;
  double net_length{0};
  double d_min{0};
  double d_rest{0};
  double step_time{0.2};
  Trajectory left, right;
  CostTerms cost;
  std::vector<NetSearchEntry> net_search;
  Timing timing;
  OptimizerSummary optimizer;
  bool feasible{false};
  std::vector<Violation> violations;
  bool operator==(const Plan&) const = default;
};

}  // namespace duo::core
