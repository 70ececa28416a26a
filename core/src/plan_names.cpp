// The strings of plan.md's enumerations: a plan's status and the feasibility checks. One
// table per enumeration serves both directions, so writer and readers cannot disagree.
#include <array>
#include <cstddef>
#include <string_view>
#include <utility>

#include "duo/core/plan.hpp"

namespace duo::core {
namespace {

constexpr std::array<std::pair<PlanStatus, const char*>, 3> kStatusNames{{
    {PlanStatus::kOk, "ok"},
    {PlanStatus::kInfeasible, "infeasible"},
    {PlanStatus::kError, "error"},
}};

// Row i is check i + 1, named as in plan.md.
constexpr std::array<std::pair<FeasibilityCheck, const char*>, 8> kCheckNames{{
    {FeasibilityCheck::kEnds, "ends"},
    {FeasibilityCheck::kSteps, "steps"},
    {FeasibilityCheck::kSeparation, "separation"},
    {FeasibilityCheck::kClearance, "clearance"},
    {FeasibilityCheck::kObjects, "objects"},
    {FeasibilityCheck::kGathering, "gathering"},
    {FeasibilityCheck::kEnclosure, "enclosure"},
    {FeasibilityCheck::kHeading, "heading"},
}};

// A table lookup loses the switch's -Wswitch warning for a new value; these keep the tables
// honest: one row per value, in the enum's order.
constexpr bool in_order() {
  for (std::size_t i = 0; i < kStatusNames.size(); ++i) {
    if (static_cast<std::size_t>(kStatusNames[i].first) != i) return false;
  }
  for (std::size_t i = 0; i < kCheckNames.size(); ++i) {
    if (static_cast<std::size_t>(kCheckNames[i].first) != i + 1) return false;
  }
  return true;
}
static_assert(in_order(), "one row per value, in the enum's order");
static_assert(kStatusNames.size() == static_cast<std::size_t>(PlanStatus::kError) + 1);
static_assert(kCheckNames.size() == static_cast<std::size_t>(FeasibilityCheck::kHeading));

}  // namespace

const char* to_string(PlanStatus s) {
  for (const auto& [status, name] : kStatusNames) {
    if (status == s) return name;
  }
  return "error";  // only for a value cast from outside the enum
}

std::optional<PlanStatus> parse_plan_status(std::string_view text) {
  for (const auto& [status, name] : kStatusNames) {
    if (text == name) return status;
  }
  return std::nullopt;
}

const char* to_string(FeasibilityCheck c) {
  for (const auto& [check, name] : kCheckNames) {
    if (check == c) return name;
  }
  return "unknown";  // only for a value cast from outside the enum
}

int check_number(FeasibilityCheck c) { return static_cast<int>(c); }

std::optional<FeasibilityCheck> parse_feasibility_check(std::string_view text) {
  for (const auto& [check, name] : kCheckNames) {
    if (text == name) return check;
  }
  return std::nullopt;
}

std::optional<FeasibilityCheck> feasibility_check_from_number(int number) {
  if (number < 1 || number > static_cast<int>(kCheckNames.size())) return std::nullopt;
  return kCheckNames[static_cast<std::size_t>(number - 1)].first;
}

}  // namespace duo::core
