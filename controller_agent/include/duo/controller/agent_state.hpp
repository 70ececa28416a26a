#pragma once
// The agent's state and the strings of ControllerStatus.state, apart from agent.hpp so that
// readers of controller_status (duo demo, the partner agent) parse it with the same table.

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "duo/common/enum_table.hpp"

namespace duo::controller {

//! idle: no plan; waiting: a plan whose start is ahead; tracking; holding: past the plan's end,
//! holding the final pose at rest; done: zero torque after the hold; stopped: the safe state.
enum class AgentState { kIdle, kWaiting, kTracking, kHolding, kDone, kStopped };
//! The one table of ControllerStatus.state's strings, for the writer and its readers.
constexpr auto enum_table(AgentState) {
  using S = AgentState;
  return std::array<std::pair<S, const char*>, 6>{{{S::kIdle, "idle"},
                                                   {S::kWaiting, "waiting"},
                                                   {S::kTracking, "tracking"},
                                                   {S::kHolding, "holding"},
                                                   {S::kDone, "done"},
                                                   {S::kStopped, "stopped"}}};
}
static_assert(enum_table_complete(enum_table(AgentState{}), AgentState::kStopped));
//! The strings of ControllerStatus.state: idle | waiting | tracking | holding | done | stopped.
const char* to_string(AgentState s);
//! The state a ControllerStatus.state string names; nullopt for any other string (a newer or
//! broken sender), which the reader must handle itself.
std::optional<AgentState> parse_agent_state(std::string_view text);

}  // namespace duo::controller
