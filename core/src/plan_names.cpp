// The strings of plan.md's enumerations, from their one table each (plan.hpp).
#include "duo/core/plan.hpp"

namespace duo::core {

const char* to_string(PlanStatus s) { return enum_name(s, "error"); }

std::optional<PlanStatus> parse_plan_status(std::string_view text) {
  return enum_from_name<PlanStatus>(text);
}

const char* to_string(FeasibilityCheck c) { return enum_name(c, "unknown"); }

int check_number(FeasibilityCheck c) { return static_cast<int>(c); }

std::optional<FeasibilityCheck> parse_feasibility_check(std::string_view text) {
  return enum_from_name<FeasibilityCheck>(text);
}

std::optional<FeasibilityCheck> feasibility_check_from_number(int number) {
  constexpr auto table = enum_table(FeasibilityCheck::kEnds);
  if (number < 1 || number > static_cast<int>(table.size())) return std::nullopt;
  return table[static_cast<std::size_t>(number - 1)].first;
}

}  // namespace duo::core
