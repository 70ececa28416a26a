// BridgeStatus.state: every state's string (BridgeStatus.idl) and back.

#include <gtest/gtest.h>

#include <utility>

#include "duo/hardware_bridge/bridge_state.hpp"

namespace duo::hardware_bridge {
namespace {

TEST(BridgeState, EveryStateRoundTripsThroughItsString) {
  const std::pair<BridgeState, const char*> expected[] = {
      {BridgeState::kInitializing, "initializing"},
      {BridgeState::kRunning, "running"},
      {BridgeState::kStopped, "stopped"},
      {BridgeState::kDisconnected, "disconnected"},
      {BridgeState::kFault, "fault"}};
  for (const auto& [state, name] : expected) {
    EXPECT_EQ(to_string(state), name);
    EXPECT_EQ(parse_bridge_state(name), state) << name;
  }
}

TEST(BridgeState, AnUnknownStringIsRefused) {
  for (const char* text : {"", "Running", "running ", "faulted", "unknown", "idle"}) {
    EXPECT_FALSE(parse_bridge_state(text)) << "'" << text << "'";
  }
}

}  // namespace
}  // namespace duo::hardware_bridge
