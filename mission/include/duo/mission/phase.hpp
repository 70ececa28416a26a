#pragma once
// The mission's phase and progress as /duo/mission carries them (MissionState.idl, 2 Hz).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "duo/common/enum_table.hpp"

namespace duo::mission {

//! MissionState.state; aborted: ended by an interrupt or `duo mission abort`.
enum class MissionPhase { kPlanning, kPreflight, kStarting, kExecuting, kDone, kFailed, kAborted };
constexpr auto enum_table(MissionPhase) {
  using P = MissionPhase;
  return std::array<std::pair<P, const char*>, 7>{{{P::kPlanning, "planning"},
                                                   {P::kPreflight, "preflight"},
                                                   {P::kStarting, "starting"},
                                                   {P::kExecuting, "executing"},
                                                   {P::kDone, "done"},
                                                   {P::kFailed, "failed"},
                                                   {P::kAborted, "aborted"}}};
}
static_assert(enum_table_complete(enum_table(MissionPhase{}), MissionPhase::kAborted));
//! planning | preflight | starting | executing | done | failed | aborted.
const char* to_string(MissionPhase phase);
//! The phase a MissionState.state string names; nullopt for any other string.
std::optional<MissionPhase> parse_mission_phase(std::string_view text);
//! done, failed or aborted: nothing follows.
bool is_final(MissionPhase phase);

//! One /duo/mission message.
struct MissionProgress {
  std::string scenario;
  MissionPhase state{MissionPhase::kPlanning};
  std::string message;
  unsigned plan_id{0};
  double elapsed{0};   // [s] since the plan's start (negative before it)
  double progress{0};  // 0..1 of the plan's duration
  int objects_total{0};
  int objects_in_net{0};
};

}  // namespace duo::mission
