// PlanTask_Response.error_code: every code's string (the contract of PlanTask.idl) and back.

#include <gtest/gtest.h>

#include <string_view>
#include <utility>

#include "duo/planner_service/error_code.hpp"
#include "duo/planner_service/planning_pool.hpp"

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

TEST(PlanTaskErrorCode, EachEndOfAJobMapsOntoOneCode) {
  using planner::PlanFailure;
  core::Plan error;
  error.status = core::PlanStatus::kError;
  core::Plan ok;
  ok.status = core::PlanStatus::kOk;
  core::Plan infeasible;
  infeasible.status = core::PlanStatus::kInfeasible;
  EXPECT_EQ(error_code_of(ok, JobEnd::kPlanned, PlanFailure::kNone), std::nullopt);
  EXPECT_EQ(error_code_of(infeasible, JobEnd::kPlanned, PlanFailure::kNone), std::nullopt);
  const std::pair<PlanFailure, ErrorCode> planned[] = {
      {PlanFailure::kBadLimits, ErrorCode::kBadRequest},
      {PlanFailure::kNoPath, ErrorCode::kPlanningFailed},
      {PlanFailure::kTooManyPoints, ErrorCode::kPlanningFailed},
      {PlanFailure::kTimeLimit, ErrorCode::kPlanningFailed},
      {PlanFailure::kCancelled, ErrorCode::kCancelled},
      {PlanFailure::kInternal, ErrorCode::kInternal},
      {PlanFailure::kNone, ErrorCode::kInternal}};
  for (const auto& [failure, code] : planned) {
    EXPECT_EQ(error_code_of(error, JobEnd::kPlanned, failure), code) << to_string(failure);
  }
  // How the job ended comes first: the pool's own cancel, shutdown, or a planner that threw.
  EXPECT_EQ(error_code_of(error, JobEnd::kCancelled, PlanFailure::kCancelled),
            ErrorCode::kCancelled);
  EXPECT_EQ(error_code_of(error, JobEnd::kShuttingDown, PlanFailure::kCancelled),
            ErrorCode::kShuttingDown);
  EXPECT_EQ(error_code_of(error, JobEnd::kFailed, PlanFailure::kInternal), ErrorCode::kInternal);
}

}  // namespace
}  // namespace duo::planner_service
