// PlanTask_Response.error_code: every code's string (the contract of PlanTask.idl) and back.

#include <gtest/gtest.h>

#include <string_view>
#include <utility>

#include "duo/planner_service/error_code.hpp"

namespace duo::planner_service {
namespace {

TEST(PlanTaskErrorCode, EveryCodeRoundTripsThroughItsString) {
  const std::pair<ErrorCode, std::string_view> expected[] = {
      {ErrorCode::kBadRequest, "bad_request"},
      {ErrorCode::kBusy, "busy"},
      {ErrorCode::kCancelled, "cancelled"},
      {ErrorCode::kShuttingDown, "shutting_down"},
      {ErrorCode::kPlanningFailed, "planning_failed"},
      {ErrorCode::kInternal, "internal"}};
  for (const auto& [code, name] : expected) {
    EXPECT_EQ(to_string(code), name);
    EXPECT_EQ(parse_error_code(name), code) << name;
  }
}

TEST(PlanTaskErrorCode, AnUnknownOrEmptyStringIsRefused) {
  for (const char* text : {"", "Busy", "busy ", "error", "timeout", "canceled"}) {
    EXPECT_FALSE(parse_error_code(text)) << "'" << text << "'";
  }
}

}  // namespace
}  // namespace duo::planner_service
