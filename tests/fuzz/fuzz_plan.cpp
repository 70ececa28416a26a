// Fuzzes the plan reader: any text is a plan or one clear PlanFileError. A plan that reads
// must write back to the same plan, and the checker must run on it without failing.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "duo/common/log.hpp"
#include "duo/core/feasibility.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/core/scenario.hpp"

namespace {
const duo::core::Scenario& scenario() {
  static const duo::core::Scenario s =
      duo::core::load_scenario(DUO_SOURCE_DIR "/scenarios/open-3.yaml");
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  duo::log::set_level("off");
  scenario();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  duo::core::Plan plan;
  try {
    plan = duo::core::plan_from_json(text, "fuzz.json");
  } catch (const duo::core::PlanFileError& e) {
    const std::string what = e.what();
    if (what.rfind("error: fuzz.json", 0) != 0 || what.find('\n') != std::string::npos) {
      std::abort();
    }
    return 0;
  }
  if (!(duo::core::plan_from_json(duo::core::plan_to_json(plan), "again") == plan)) std::abort();
  if (!plan.left.empty() && plan.left.size() <= 2000) {
    const auto report = duo::core::check_plan(scenario(), plan);
    if (report.feasible != report.violations.empty()) std::abort();
  }
  return 0;
}
