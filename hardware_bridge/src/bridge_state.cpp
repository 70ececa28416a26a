#include "duo/hardware_bridge/bridge_state.hpp"

namespace duo::hardware_bridge {

std::string to_string(BridgeState state) { return enum_name(state, "unknown"); }

std::optional<BridgeState> parse_bridge_state(std::string_view text) {
  return enum_from_name<BridgeState>(text);
}

}  // namespace duo::hardware_bridge
