#pragma once
// A ROS 2 participant played by Cyclone DDS (cyclone_ros2.c) beside our nodes, both on loopback
// only: for tests/ros2_interop and any test of a topic Cyclone publishes (its `pose` mode).

#include <map>
#include <memory>
#include <string>

#include "duo/test/process.hpp"

namespace duo::test {

//! Whether cyclone_ros2 was built (Cyclone DDS installed: cyclonedds-dev, cyclonedds-tools).
inline constexpr bool kHaveCyclone = DUO_HAVE_CYCLONE != 0;

//! The Fast DDS profile our side uses with it (DUO_DDS_PROFILE, --dds-profile, or
//! app::set_dds_profile before this process's first node): UDPv4 on 127.0.0.1 alone. Cyclone
//! bound to the loopback interface ignores a participant whose locators are all elsewhere.
inline const char* const kLoopbackProfile = DUO_SOURCE_DIR "/tests/ros2_interop/loopback.xml";

//! Cyclone on the loopback interface alone, which has no multicast: it finds our participants by
//! unicast to 127.0.0.1 on the ports of participant indices 0..31 (ours take the lowest free ones
//! of the domain), and they answer it at the 127.0.0.1 locators it announces. Ours do not know
//! its port, so it announces itself every 500 ms (Cyclone's default is 30 s): a `duo` started
//! after it finds it within its discovery window.
inline const char* const kCycloneLoopbackOnly =
    "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>31"
    "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "<SPDPInterval>500 ms</SPDPInterval></Discovery></Domain></CycloneDDS>";

//! Starts `cyclone_ros2 MODE DOMAIN` (listen, talker or pose; see cyclone_ros2.c).
inline std::unique_ptr<Process> start_cyclone(const std::string& mode, int domain) {
  return std::make_unique<Process>(
      std::vector<std::string>{DUO_TEST_BIN_DIR "/cyclone_ros2", mode, std::to_string(domain)},
      std::map<std::string, std::string>{{"CYCLONEDDS_URI", kCycloneLoopbackOnly}});
}

}  // namespace duo::test
