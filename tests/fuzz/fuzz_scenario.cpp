// Fuzzes the scenario reader: any text is either a scenario or one clear ScenarioError, never a
// crash, a hang, a leak or another exception.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "duo/common/log.hpp"
#include "duo/core/scenario.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  duo::log::set_level("off");  // net.search with a fixed length warns; keep the run quiet
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // Images resolve against the shipped scenarios, so "maps/room.pgm" is found.
    const duo::core::Scenario s =
        duo::core::parse_scenario(text, "fuzz.yaml", DUO_SOURCE_DIR "/scenarios");
    if (s.objects.empty() || s.circles.empty() || s.grid.width() <= 0) std::abort();
  } catch (const duo::core::ScenarioError& e) {
    const std::string what = e.what();
    // The one-line form of scenario.md.
    if (what.rfind("error: fuzz.yaml: ", 0) != 0 || what.find('\n') != std::string::npos) {
      std::abort();
    }
  }
  return 0;
}
