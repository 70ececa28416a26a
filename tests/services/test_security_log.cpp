// SecurityLog::describe (services/src/dds/security_log.hpp): Fast DDS 2.9.1's SECURITY log
// lines about remote participants and endpoints, as they came out of it here, become one line
// naming the participant by the name it claimed; other lines become none.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dds/authentication_watch.hpp"
#include "dds/security_log.hpp"

namespace {

using duo::services::PendingAuthentications;
using duo::services::SecurityLog;
using namespace std::chrono_literals;

TEST(SecurityLog, ARefusedRemoteWriterIsNamedWithItsTopicAndParticipant) {
  SecurityLog::remember("ee.4b.7a.fe.64.63.a1.6e.4d.61.8c.ec", "/duo/_duo_topic_pub_raw");
  EXPECT_EQ(SecurityLog::describe(
                "Error checking create remote writer ee.4b.7a.fe.64.63.a1.6e.4d.61.8c.ec|0.0.3.3 "
                "(rt/duo/left/wheel_torque topic not found in allow rule. "
                "(./src/cpp/security/accesscontrol/Permissions.cpp:1247))"),
            "refused the writer ee.4b.7a.fe.64.63.a1.6e.4d.61.8c.ec|0.0.3.3 of participant "
            "ee.4b.7a.fe.64.63.a1.6e.4d.61.8c.ec (\"/duo/_duo_topic_pub_raw\"): "
            "rt/duo/left/wheel_torque topic not found in allow rule (its permissions do not "
            "allow it)");
  SecurityLog::remember("ee.4b.7a.fe.64.63.a1.6e.4d.61.8c.ec", "");
}

TEST(SecurityLog, PermissionsOfAnotherCaAreNamed) {
  EXPECT_EQ(
      SecurityLog::describe(
          "Error validating remote permissions for c2.be.30.5c.d8.8d.76.de.f7.f8.17.6d|0.0.1.c1 "
          "(Failed verification of the permissions file "
          "(./src/cpp/security/accesscontrol/Permissions.cpp:544))."),
      "refused participant c2.be.30.5c.d8.8d.76.de.f7.f8.17.6d: its permissions are not "
      "signed by this keystore's permissions CA (Failed verification of the permissions "
      "file)");
}

TEST(SecurityLog, OtherLinesSayNothing) {
  EXPECT_EQ(SecurityLog::describe("Error verifying certificate"), "");
  EXPECT_EQ(SecurityLog::describe(""), "");
  EXPECT_EQ(SecurityLog::describe("Error checking create remote writer (no guid)"), "");
}

TEST(PendingAuthentications, AParticipantThatDoesNotAuthenticateIsToldOnceAfterThePatience) {
  PendingAuthentications p;
  const auto t0 = PendingAuthentications::Time{} + 100s;
  p.discovered("aa.bb", "/duo/_duo_topic_pub_raw", t0);
  p.discovered("cc.dd", "/duo/left/bridge", t0);
  EXPECT_EQ(p.authenticated("cc.dd", t0 + 1s), "");  // in time: nothing to say
  EXPECT_TRUE(p.pending("aa.bb"));
  EXPECT_FALSE(p.pending("cc.dd"));
  EXPECT_TRUE(p.overdue(t0 + PendingAuthentications::kPatience - 1ms).empty());
  const auto lines = p.overdue(t0 + PendingAuthentications::kPatience);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], ::testing::StartsWith("participant aa.bb (\"/duo/_duo_topic_pub_raw\") "
                                              "has not authenticated 3 s after"));
  EXPECT_TRUE(p.overdue(t0 + 10s).empty());  // once
  EXPECT_EQ(p.left("aa.bb", t0 + 11s), "");  // told already
  p.discovered("ee.ff", "/late", t0);
  EXPECT_EQ(p.overdue(t0 + 5s).size(), 1u);
  EXPECT_EQ(p.authenticated("ee.ff", t0 + 7500ms),
            "participant ee.ff (\"/late\") authenticated after all, 7.50 s after it was "
            "discovered");
}

TEST(PendingAuthentications, OneThatLeavesBeforeItsPatienceIsToldUnlessItLeftAtOnce) {
  PendingAuthentications p;
  const auto t0 = PendingAuthentications::Time{} + 100s;
  p.discovered("aa.bb", "/x", t0);
  EXPECT_EQ(p.left("aa.bb", t0 + 1500ms),
            "participant aa.bb (\"/x\") left without having authenticated: it got none of our "
            "data");
  p.discovered("aa.bb", "/x", t0);
  EXPECT_EQ(p.left("aa.bb", t0 + 200ms), "");  // a handshake takes longer than that here
  EXPECT_EQ(p.left("never.seen", t0), "");
}

}  // namespace
