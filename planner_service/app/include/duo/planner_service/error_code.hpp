#pragma once
// PlanTask_Response.error_code (idl/duo_msgs/srv/PlanTask.idl): why a reply with status
// `error` carries no plan. Written by duo-planner, read by its clients (duo plan --remote,
// duo demo); one table serves both, so they cannot drift apart.

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "duo/common/enum_table.hpp"

namespace duo::planner_service {

enum class ErrorCode {
  kBadRequest,      // the request itself is malformed or out of limits: fix it, do not retry
  kBusy,            // every worker busy and the queue full: retry later
  kCancelled,       // the client cancelled it
  kShuttingDown,    // the service is stopping: retry on another (or a restarted) service
  kPlanningFailed,  // a valid request the planner could not plan (no path, time limit)
  kInternal,        // the service failed (the planner threw): a bug to report
};
constexpr auto enum_table(ErrorCode) {
  using C = ErrorCode;
  return std::array<std::pair<C, const char*>, 6>{{{C::kBadRequest, "bad_request"},
                                                   {C::kBusy, "busy"},
                                                   {C::kCancelled, "cancelled"},
                                                   {C::kShuttingDown, "shutting_down"},
                                                   {C::kPlanningFailed, "planning_failed"},
                                                   {C::kInternal, "internal"}}};
}
static_assert(enum_table_complete(enum_table(ErrorCode{}), ErrorCode::kInternal));

//! bad_request | busy | cancelled | shutting_down | planning_failed | internal.
const char* to_string(ErrorCode code);
//! The code a reply's error_code names; nullopt for any other string, the empty one included
//! (ok and infeasible replies carry none).
std::optional<ErrorCode> parse_error_code(std::string_view text);

}  // namespace duo::planner_service
