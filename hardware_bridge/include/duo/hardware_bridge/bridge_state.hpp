#pragma once
// The bridge's state and the strings of BridgeStatus.state, apart from bridge.hpp so that
// readers of bridge_status (duo demo, tools) can parse the state without the serial stack.

#include <optional>
#include <string>
#include <string_view>

namespace duo::hardware_bridge {

enum class BridgeState { kInitializing, kRunning, kStopped, kDisconnected, kFault };
//! The strings of BridgeStatus.state: initializing | running | stopped | disconnected | fault.
std::string to_string(BridgeState state);
//! The state a BridgeStatus.state string names; nullopt for any other string (a newer or
//! broken sender), which the reader must handle itself.
std::optional<BridgeState> parse_bridge_state(std::string_view text);

}  // namespace duo::hardware_bridge
