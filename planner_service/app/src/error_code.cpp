#include "duo/planner_service/error_code.hpp"

namespace duo::planner_service {

const char* to_string(ErrorCode code) { return enum_name(code, "internal"); }

std::optional<ErrorCode> parse_error_code(std::string_view text) {
  return enum_from_name<ErrorCode>(text);
}

}  // namespace duo::planner_service
