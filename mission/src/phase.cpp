#include "duo/mission/phase.hpp"

namespace duo::mission {

const char* to_string(MissionPhase phase) { return enum_name(phase, "failed"); }

std::optional<MissionPhase> parse_mission_phase(std::string_view text) {
  return enum_from_name<MissionPhase>(text);
}

bool is_final(MissionPhase phase) {
  return phase == MissionPhase::kDone || phase == MissionPhase::kFailed ||
         phase == MissionPhase::kAborted;
}

}  // namespace duo::mission
