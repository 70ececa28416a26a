#include "duo/controller/agent_state.hpp"

#include <array>
#include <cstddef>
#include <utility>

namespace duo::controller {
namespace {

// One table for both directions, so that a state's string cannot differ between the writer
// (duo-controller) and the readers.
constexpr std::array<std::pair<AgentState, const char*>, 6> kNames{{
    {AgentState::kIdle, "idle"},
    {AgentState::kWaiting, "waiting"},
    {AgentState::kTracking, "tracking"},
    {AgentState::kHolding, "holding"},
    {AgentState::kDone, "done"},
    {AgentState::kStopped, "stopped"},
}};

// A table lookup loses the switch's -Wswitch warning for a new state; this keeps it honest:
// one row per state, in the enum's order.
constexpr bool covers_every_state() {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (static_cast<std::size_t>(kNames[i].first) != i) return false;
  }
  return kNames.size() == static_cast<std::size_t>(AgentState::kStopped) + 1;
}
static_assert(covers_every_state(), "kNames needs one row per AgentState, in order");

}  // namespace

const char* to_string(AgentState s) {
  for (const auto& [state, name] : kNames) {
    if (state == s) return name;
  }
  return "unknown";  // only for a value cast from outside the enum
}

std::optional<AgentState> parse_agent_state(std::string_view text) {
  for (const auto& [state, name] : kNames) {
    if (text == name) return state;
  }
  return std::nullopt;
}

}  // namespace duo::controller
