#include "duo/planner_service/error_code.hpp"

#include <array>
#include <cstddef>
#include <utility>

namespace duo::planner_service {
namespace {

constexpr std::array<std::pair<ErrorCode, const char*>, 6> kNames{{
    {ErrorCode::kBadRequest, "bad_request"},
    {ErrorCode::kBusy, "busy"},
    {ErrorCode::kCancelled, "cancelled"},
    {ErrorCode::kShuttingDown, "shutting_down"},
    {ErrorCode::kPlanningFailed, "planning_failed"},
    {ErrorCode::kInternal, "internal"},
}};

// A table lookup loses the switch's -Wswitch warning for a new code; this keeps it honest:
// one row per code, in the enum's order.
constexpr bool covers_every_code() {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (static_cast<std::size_t>(kNames[i].first) != i) return false;
  }
  return kNames.size() == static_cast<std::size_t>(ErrorCode::kInternal) + 1;
}
static_assert(covers_every_code(), "kNames needs one row per ErrorCode, in order");

}  // namespace

const char* to_string(ErrorCode code) {
  for (const auto& [c, name] : kNames) {
    if (c == code) return name;
  }
  return "internal";  // only for a value cast from outside the enum
}

std::optional<ErrorCode> parse_error_code(std::string_view text) {
  for (const auto& [c, name] : kNames) {
    if (text == name) return c;
  }
  return std::nullopt;
}

}  // namespace duo::planner_service
