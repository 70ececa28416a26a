#pragma once
// Plan files: the JSON of ../shared/spec/plan.md. Part of tetherduo::core_io (nlohmann-json), so
// that the robots' programs, which take plans from /duo/plan, do not need it.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "duo/core/plan.hpp"

namespace duo::core {

//! A plan file that cannot be used: what() names the file, the key and the fault.
class PlanFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! JSON of plan.md. Reading validates shapes, lengths and finiteness; throws PlanFileError.
std::string plan_to_json(const Plan& plan);
Plan plan_from_json(const std::string& text, const std::string& display_name);
void save_plan(const Plan& plan, const std::filesystem::path& file);
Plan load_plan(const std::filesystem::path& file);

}  // namespace duo::core
