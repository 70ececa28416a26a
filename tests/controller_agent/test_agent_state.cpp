// ControllerStatus.state: every state's string (ControllerStatus.idl) and back.

#include <gtest/gtest.h>

#include <string_view>
#include <utility>

#include "duo/controller/agent_state.hpp"

namespace duo::controller {
namespace {

TEST(ControllerAgentState, EveryStateRoundTripsThroughItsString) {
  const std::pair<AgentState, std::string_view> expected[] = {
      {AgentState::kIdle, "idle"},         {AgentState::kWaiting, "waiting"},
      {AgentState::kTracking, "tracking"}, {AgentState::kHolding, "holding"},
      {AgentState::kDone, "done"},         {AgentState::kStopped, "stopped"}};
  for (const auto& [state, name] : expected) {
    EXPECT_EQ(to_string(state), name);
    EXPECT_EQ(parse_agent_state(name), state) << name;
  }
}

TEST(ControllerAgentState, AnUnknownStringIsRefused) {
  for (const char* text : {"", "Tracking", "tracking ", "running", "unknown", "fault"}) {
    EXPECT_FALSE(parse_agent_state(text)) << "'" << text << "'";
  }
}

}  // namespace
}  // namespace duo::controller
