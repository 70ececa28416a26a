#include "duo/hardware_bridge/bridge_state.hpp"

#include <array>
#include <cstddef>
#include <utility>

namespace duo::hardware_bridge {
namespace {

// One table for both directions, so that a state's string cannot differ between the writer
// (duo-bridge) and the readers.
constexpr std::array<std::pair<BridgeState, std::string_view>, 5> kNames{{
    {BridgeState::kInitializing, "initializing"},
    {BridgeState::kRunning, "running"},
    {BridgeState::kStopped, "stopped"},
    {BridgeState::kDisconnected, "disconnected"},
    {BridgeState::kFault, "fault"},
}};

// A table lookup loses the switch's -Wswitch warning for a new state; this keeps it honest:
// one row per state, in the enum's order.
constexpr bool covers_every_state() {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (static_cast<std::size_t>(kNames[i].first) != i) return false;
  }
  return kNames.size() == static_cast<std::size_t>(BridgeState::kFault) + 1;
}
static_assert(covers_every_state(), "kNames needs one row per BridgeState, in order");

}  // namespace

std::string to_string(BridgeState state) {
  for (const auto& [s, name] : kNames) {
    if (s == state) return std::string(name);
  }
  return "unknown";  // only for a value cast from outside the enum
}

std::optional<BridgeState> parse_bridge_state(std::string_view text) {
  for (const auto& [s, name] : kNames) {
    if (name == text) return s;
  }
  return std::nullopt;
}

}  // namespace duo::hardware_bridge
