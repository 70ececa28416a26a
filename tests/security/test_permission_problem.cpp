// permission_problem (security/src/identity_check.cpp): Fast DDS 2.9.1's rules on the signed
// documents, on the keystore's own and on hand-written ones.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "duo/security/documents.hpp"
#include "duo/security/identity_check.hpp"
#include "duo/security/keystore.hpp"
#include "duo/security/roles.hpp"
#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;
namespace sec = duo::security;
using duo::test::read_file;
using duo::test::Scratch;
using duo::test::write_file;
using testing::HasSubstr;

class PermissionProblem : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new Scratch;
    ks_ = scratch_->path() / "ks";
    sec::create_keystore(ks_);
  }
  static void TearDownTestSuite() { delete scratch_; }

  static std::string problem(const std::string& id, const std::string& topic, bool publish) {
    return sec::permission_problem(sec::enclave_files(ks_, id), id, topic, publish);
  }
  static bool may_publish(const std::string& id, const std::string& topic) {
    return problem(id, topic, true).empty();
  }
  //! An enclave like `id`'s whose permissions grant CN=<id> `rules` (allow_rule/deny_rule
  //! elements), signed by the keystore's permissions CA.
  sec::EnclaveFiles with_rules(const std::string& id, const std::string& rules) {
    const auto dir = mine_ / id;
    fs::copy(ks_ / "enclaves" / id, dir, fs::copy_options::recursive);
    const std::string xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds><permissions><grant name=")" +
                            id + R"(">
  <subject_name>CN=)" + id + R"(</subject_name>
  <validity><not_before>2000-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>
  )" + rules + R"(
  <default>DENY</default>
</grant></permissions></dds>
)";
    write_file(dir / "permissions.p7s",
               sec::sign_document(xml, ks_ / "public/permissions_ca.cert.pem",
                                  ks_ / "private/permissions_ca.key.pem"));
    return sec::enclave_files_in(dir);
  }

  static inline Scratch* scratch_{nullptr};
  static inline fs::path ks_;
  Scratch mine_;
};

constexpr const char* kDomains = "<domains><id>0</id></domains>";

TEST_F(PermissionProblem, OnlyTheirOwnControllerMayPublishTheWheelTorque) {
  for (const auto& id : sec::standard_identities()) {
    EXPECT_EQ(may_publish(id, "rt/duo/left/wheel_torque"), id == "controller-left") << id;
    EXPECT_EQ(may_publish(id, "rt/duo/left/pose"), id == "localiser-left" || id == "sim") << id;
  }
  EXPECT_EQ(problem("monitor", "rt/duo/left/wheel_torque", true),
            "no rule lets it publish rt/duo/left/wheel_torque");
}

TEST_F(PermissionProblem, EveryIdentityMayUseItsOwnTopics) {
  for (const auto& id : sec::standard_identities()) {
    const auto g = *sec::standard_grant(id);
    for (const auto& t : g.publish) {
      if (t.find('*') == std::string::npos) {
        EXPECT_EQ(problem(id, t, true), "") << id << " " << t;
      }
    }
    for (const auto& t : g.subscribe) {
      if (t.find('*') == std::string::npos) {
        EXPECT_EQ(problem(id, t, false), "") << id << " " << t;
      }
    }
  }
}

TEST_F(PermissionProblem, TheMonitorReadsButDoesNotWrite) {
  EXPECT_EQ(problem("monitor", "rt/duo/left/wheel_torque", false), "");  // '*' crosses '/'
  EXPECT_EQ(problem("monitor", "rr/duo/left/controller/clockReply", false), "");
  EXPECT_NE(problem("monitor", "rq/duo/left/controller/clockRequest", true), "");
  EXPECT_EQ(problem("monitor", "rt/duo/stop", true), "");
  EXPECT_EQ(problem("monitor", "ros_discovery_info", true), "");
  EXPECT_EQ(problem("operator", "rq/duo/left/controller/clockRequest", true), "");
  EXPECT_EQ(problem("operator", "rt/duo/left/wheel_torque", true),
            "no rule lets it publish rt/duo/left/wheel_torque");
  // Anything outside our names: the catch-all governance rule, then no grant.
  EXPECT_EQ(problem("operator", "rt/chatter", false), "no rule lets it subscribe rt/chatter");
}

TEST_F(PermissionProblem, TheFirstRuleListingTheTopicDecides) {
  const std::string deny = std::string("<deny_rule>") + kDomains +
                           "<publish><topics><topic>rt/duo/left/*</topic></topics></publish>"
                           "</deny_rule>";
  const std::string allow = std::string("<allow_rule>") + kDomains +
                            "<publish><topics><topic>rt/duo/left/pose</topic></topics></publish>"
                            "</allow_rule>";
  const auto denied_first = with_rules("localiser-left", deny + allow);
  EXPECT_EQ(sec::permission_problem(denied_first, "localiser-left", "rt/duo/left/pose", true),
            "publish rt/duo/left/pose is denied by a deny rule");
  // '*' crosses '/': the deny rule covers a deeper name too.
  EXPECT_EQ(sec::permission_problem(denied_first, "localiser-left", "rt/duo/left/a/b", true),
            "publish rt/duo/left/a/b is denied by a deny rule");
  // A rule that lists the topic only for subscribing does not decide publishing.
  EXPECT_EQ(sec::permission_problem(denied_first, "localiser-left", "rt/duo/left/pose", false),
            "no rule lets it subscribe rt/duo/left/pose");
  const auto allowed_first = with_rules("localiser-right", allow + deny);
  EXPECT_EQ(sec::permission_problem(allowed_first, "localiser-right", "rt/duo/left/pose", true),
            "");
  EXPECT_EQ(sec::permission_problem(allowed_first, "localiser-right", "rt/duo/left/scan", true),
            "publish rt/duo/left/scan is denied by a deny rule");
}

TEST_F(PermissionProblem, ARuleForPartitionsDoesNotCoverOurs) {
  const auto f = with_rules(
      "planner", std::string("<allow_rule>") + kDomains +
                     "<publish><topics><topic>rr/duo/planReply</topic></topics>"
                     "<partitions><partition>p1</partition></partitions></publish></allow_rule>");
  EXPECT_THAT(sec::permission_problem(f, "planner", "rr/duo/planReply", true),
              HasSubstr("names partitions, ours have none"));
}

TEST_F(PermissionProblem, ATopicNoGovernanceRuleCovers) {
  const auto dir = mine_ / "gov";
  fs::copy(ks_ / "enclaves/planner", dir, fs::copy_options::recursive);
  auto governance = sec::governance_xml();
  const auto catch_all = governance.find("<topic_expression>*</topic_expression>");
  ASSERT_NE(catch_all, std::string::npos);
  governance.replace(catch_all, 37, "<topic_expression>other/*</topic_expression>");
  write_file(dir / "governance.p7s",
             sec::sign_document(governance, ks_ / "public/permissions_ca.cert.pem",
                                ks_ / "private/permissions_ca.key.pem"));
  const auto f = sec::enclave_files_in(dir);
  EXPECT_EQ(sec::permission_problem(f, "planner", "chatter", true),
            "no governance rule covers chatter");
  EXPECT_EQ(sec::permission_problem(f, "planner", "rr/duo/planReply", true), "");
}

TEST_F(PermissionProblem, DocumentsThatDoNotVerifyAreTheProblem) {
  const auto dir = mine_ / "bad";
  fs::copy(ks_ / "enclaves/planner", dir, fs::copy_options::recursive);
  auto p7s = read_file(dir / "permissions.p7s");
  p7s.replace(p7s.find("rr/duo/planReply"), 16, "rr/duo/planReplz");
  write_file(dir / "permissions.p7s", p7s);
  EXPECT_THAT(
      sec::permission_problem(sec::enclave_files_in(dir), "planner", "rr/duo/planReply", true),
      HasSubstr("permissions.p7s was changed after it was signed"));
}

}  // namespace
