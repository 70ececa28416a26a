// MissionState.state on /duo/mission: every phase's string (MissionState.idl) and back.

#include <gtest/gtest.h>

#include <string_view>
#include <utility>

#include "duo/mission/phase.hpp"

namespace duo::mission {
namespace {

TEST(MissionPhase, EveryPhaseRoundTripsThroughItsString) {
  const std::pair<MissionPhase, std::string_view> expected[] = {
      {MissionPhase::kPlanning, "planning"}, {MissionPhase::kPreflight, "preflight"},
      {MissionPhase::kStarting, "starting"}, {MissionPhase::kExecuting, "executing"},
      {MissionPhase::kDone, "done"},         {MissionPhase::kFailed, "failed"},
      {MissionPhase::kAborted, "aborted"}};
  for (const auto& [phase, name] : expected) {
    EXPECT_EQ(to_string(phase), name);
    EXPECT_EQ(parse_mission_phase(name), phase) << name;
  }
}

TEST(MissionPhase, AnUnknownStringIsRefused) {
  for (const char* text : {"", "Done", "done ", "running", "success"}) {
    EXPECT_FALSE(parse_mission_phase(text)) << "'" << text << "'";
  }
}

}  // namespace
}  // namespace duo::mission
