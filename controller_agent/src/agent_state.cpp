#include "duo/controller/agent_state.hpp"

namespace duo::controller {

const char* to_string(AgentState s) { return enum_name(s, "unknown"); }

std::optional<AgentState> parse_agent_state(std::string_view text) {
  return enum_from_name<AgentState>(text);
}

}  // namespace duo::controller
