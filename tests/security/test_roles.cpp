// The grants of the standard identities (security/src/roles.cpp): least privilege as issue 18
// states it, and every topic a role reads written by some other role.
#include <fnmatch.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "duo/security/roles.hpp"

namespace {

using duo::security::identity_problem;
using duo::security::standard_grant;
using duo::security::standard_identities;

bool lists(const std::vector<std::string>& patterns, const std::string& topic) {
  return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
    return ::fnmatch(p.c_str(), topic.c_str(), FNM_NOESCAPE) == 0;
  });
}

//! The identities whose grant lets them publish `topic`, sorted.
std::vector<std::string> publishers(const std::string& topic) {
  std::vector<std::string> out;
  for (const auto& id : standard_identities()) {
    if (lists(standard_grant(id)->publish, topic)) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

using Names = std::vector<std::string>;

TEST(SecurityRoles, TheTenStandardIdentities) {
  auto ids = standard_identities();
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids,
            (Names{"bridge-left", "bridge-right", "controller-left", "controller-right",
                   "localiser-left", "localiser-right", "monitor", "operator", "planner", "sim"}));
  for (const auto& id : ids) {
    ASSERT_TRUE(standard_grant(id)) << id;
    EXPECT_EQ(identity_problem(id), "") << id;
  }
  EXPECT_FALSE(standard_grant("controller"));
  EXPECT_FALSE(standard_grant("controller-middle"));
  EXPECT_FALSE(standard_grant(""));
  EXPECT_FALSE(standard_grant("Operator"));
}

TEST(SecurityRoles, EveryIdentityPublishesAndSubscribesTheGraph) {
  for (const auto& id : standard_identities()) {
    const auto g = *standard_grant(id);
    EXPECT_TRUE(lists(g.publish, "ros_discovery_info")) << id;
    EXPECT_TRUE(lists(g.subscribe, "ros_discovery_info")) << id;
  }
}

TEST(SecurityRoles, OnlyTheirOwnControllerCommandsTheWheels) {
  EXPECT_EQ(publishers("rt/duo/left/wheel_torque"), Names{"controller-left"});
  EXPECT_EQ(publishers("rt/duo/right/wheel_torque"), Names{"controller-right"});
}

TEST(SecurityRoles, OnlyTheLocaliserAndTheSimulatorPublishARobotsPose) {
  // duo-sim publishes each robot's /duo/<robot>/pose unless --no-pose (sim/app/duo_sim.cpp):
  // the sim identity belongs on the simulation's machine, never on a robot's.
  EXPECT_EQ(publishers("rt/duo/left/pose"), (Names{"localiser-left", "sim"}));
  EXPECT_EQ(publishers("rt/duo/right/pose"), (Names{"localiser-right", "sim"}));
}

TEST(SecurityRoles, OnlyTheBridgesPublishJointStatesAndOdometry) {
  for (const std::string robot : {"left", "right"}) {
    EXPECT_EQ(publishers("rt/duo/" + robot + "/joint_states"), Names{"bridge-" + robot});
    EXPECT_EQ(publishers("rt/duo/" + robot + "/odom"), Names{"bridge-" + robot});
  }
}

TEST(SecurityRoles, TheOperatorPublishesPlanMissionStopAndRequests) {
  EXPECT_EQ(publishers("rt/duo/plan"), Names{"operator"});
  EXPECT_EQ(publishers("rt/duo/mission"), Names{"operator"});
  EXPECT_EQ(publishers("rq/duo/planRequest"), Names{"operator"});
  EXPECT_EQ(publishers("rt/duo/plan/cancel"), Names{"operator"});
  EXPECT_EQ(publishers("rq/duo/left/controller/clockRequest"), Names{"operator"});
  EXPECT_EQ(publishers("rr/duo/planReply"), Names{"planner"});
  // the stop: the operator, the monitor, and every bridge and controller (fault stops, relays)
  EXPECT_EQ(publishers("rt/duo/stop"), (Names{"bridge-left", "bridge-right", "controller-left",
                                              "controller-right", "monitor", "operator"}));
}

TEST(SecurityRoles, TheMonitorReadsEverythingAndWritesOnlyTheStop) {
  const auto g = *standard_grant("monitor");
  EXPECT_EQ(g.publish, (Names{"rt/duo/stop", "ros_discovery_info"}));
  EXPECT_TRUE(lists(g.subscribe, "rt/duo/left/wheel_torque"));
  EXPECT_TRUE(lists(g.subscribe, "rt/duo/sim/objects"));
  EXPECT_FALSE(lists(g.publish, "rq/duo/left/controller/clockRequest"));
}

TEST(SecurityRoles, EveryTopicARoleReadsIsWrittenBySomeOtherRole) {
  for (const auto& id : standard_identities()) {
    const auto grant = *standard_grant(id);
    for (const auto& topic : grant.subscribe) {
      if (topic.find('*') != std::string::npos || topic == "ros_discovery_info") continue;
      bool written = false;
      for (const auto& other : standard_identities()) {
        written = written || (other != id && lists(standard_grant(other)->publish, topic));
      }
      EXPECT_TRUE(written) << id << " reads " << topic << ", which no other identity may write";
    }
  }
}

TEST(SecurityRoles, IdentityNames) {
  EXPECT_EQ(identity_problem("a"), "");
  EXPECT_EQ(identity_problem("controller-left-2"), "");
  EXPECT_EQ(identity_problem(std::string(63, 'a')), "");
  EXPECT_NE(identity_problem(std::string(64, 'a')), "");
  EXPECT_NE(identity_problem(""), "");
  EXPECT_NE(identity_problem("Operator"), "");
  EXPECT_NE(identity_problem("1abc"), "");
  EXPECT_NE(identity_problem("-abc"), "");
  EXPECT_NE(identity_problem("a_b"), "");
  EXPECT_NE(identity_problem("a,b"), "");  // would split Fast DDS's subject comparison
  EXPECT_NE(identity_problem("a/b"), "");
  EXPECT_EQ(duo::security::default_identity("controller", "left"), "controller-left");
  EXPECT_EQ(duo::security::default_identity("operator"), "operator");
}

}  // namespace
