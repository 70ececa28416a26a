#pragma once
// The bridge's state and the strings of BridgeStatus.state, apart from bridge.hpp so that
// readers of bridge_status (duo demo, tools) can parse the state without the serial stack.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "duo/common/enum_table.hpp"

namespace duo::hardware_bridge {

enum class BridgeState { kInitializing, kRunning, kStopped, kDisconnected, kFault };
//! The one table of BridgeStatus.state's strings, for the writer (duo-bridge) and its readers.
constexpr auto enum_table(BridgeState) {
  using S = BridgeState;
  return std::array<std::pair<S, const char*>, 5>{{{S::kInitializing, "initializing"},
                                                   {S::kRunning, "running"},
                                                   {S::kStopped, "stopped"},
                                                   {S::kDisconnected, "disconnected"},
                                                   {S::kFault, "fault"}}};
}
static_assert(enum_table_complete(enum_table(BridgeState{}), BridgeState::kFault));
//! The strings of BridgeStatus.state: initializing | running | stopped | disconnected | fault.
std::string to_string(BridgeState state);
//! The state a BridgeStatus.state string names; nullopt for any other string (a newer or
//! broken sender), which the reader must handle itself.
std::optional<BridgeState> parse_bridge_state(std::string_view text);

}  // namespace duo::hardware_bridge
