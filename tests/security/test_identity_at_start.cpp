// Every program checks its identity before it joins the domain (docs/security.md): a
// duo-controller refuses to start, with one line and exit 2, on an identity that is missing,
// expired, signed by another CA, or not allowed its own topics, and on a Discovery Server
// profile; with a good identity it runs and is heard by a secured reader; without security
// it says so once.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>

#include "duo/common/dds_security.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"
#include "test_keystores.hpp"

namespace {

namespace fs = std::filesystem;
using duo::services::QosProfile;
using duo::test::Process;
using duo::test::RunResult;
using duo::test::test_keystores;
using duo::test::wait_until;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

class IdentityAtStartTest : public ::testing::Test {
 protected:
  std::vector<std::string> controller(const fs::path& keystore,
                                      const std::string& identity = "") const {
    std::vector<std::string> argv = {
        duo::test::bin("duo-controller"), "--robot",    "left",           "--domain",
        std::to_string(lease.id()),       "--security", keystore.string()};
    if (!identity.empty()) argv.insert(argv.end(), {"--identity", identity});
    return argv;
  }

  //! A run that must be refused: exit 2 and one error line that contains `words`.
  static void expect_refused(const RunResult& r, const std::string& words) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    std::string last;
    std::istringstream lines(r.err);
    for (std::string l; std::getline(lines, l);) {
      if (l.rfind("error: ", 0) == 0) last = l;
    }
    EXPECT_THAT(last, HasSubstr(words)) << r.err;
  }

  //! A keystore folder of its own holding a copy of our `name` enclave, to break.
  fs::path copy_of(const std::string& name, const std::string& tag) const {
    const fs::path ks =
        fs::temp_directory_path() / ("duo-identity-" + tag + "-" + std::to_string(::getpid()));
    fs::remove_all(ks);
    fs::create_directories(ks / "enclaves" / name);
    fs::copy(test_keystores().ours / "enclaves" / name, ks / "enclaves" / name);
    return ks;
  }

  duo::test::DomainLease lease;
};

TEST_F(IdentityAtStartTest, AGoodIdentityRunsAndASecuredReaderHearsIt) {
  duo::app::set_dds_security(
      duo::app::DdsSecurity{test_keystores().ours.string(), "monitor", "the test"});
  duo::services::Node node("identity_test", "/", lease.id());
  auto status = node.create_subscription<duo_msgs::msg::ControllerStatus>(
      "/duo/left/controller_status", QosProfile::reliable());
  Process agent(controller(test_keystores().ours));
  EXPECT_TRUE(wait_until([&] { return status->latest().has_value(); }, 20s)) << agent.err();
  EXPECT_THAT(agent.err(), HasSubstr("DDS Security on: identity controller-left"));
  agent.signal(SIGTERM);
  EXPECT_EQ(agent.wait(10s), 0) << agent.err();
  duo::app::set_dds_security(std::nullopt);
}

TEST_F(IdentityAtStartTest, AMissingIdentityIsRefused) {
  const fs::path ks = copy_of("monitor", "missing");
  expect_refused(duo::test::run(controller(ks), 30s), "controller-left");
  fs::remove_all(ks);
}

TEST_F(IdentityAtStartTest, AnExpiredCertificateIsRefused) {
  const fs::path ks =
      fs::temp_directory_path() / ("duo-identity-expired-" + std::to_string(::getpid()));
  fs::remove_all(ks);
  ASSERT_EQ(duo::test::run({duo::test::bin("duo"), "security", "create-keystore", ks.string()}, 60s)
                .exit_code,
            0);
  const auto made =
      duo::test::run({duo::test::bin("duo"), "security", "create-identity", ks.string(),
                      "controller-left", "--expires", "2020-01-01", "--force"},
                     60s);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  expect_refused(duo::test::run(controller(ks), 30s), "expired");
  fs::remove_all(ks);
}

TEST_F(IdentityAtStartTest, ACertificateOfAnotherCaIsRefused) {
  const fs::path ks = copy_of("controller-left", "other-ca");
  for (const char* f : {"cert.pem", "key.pem"}) {
    fs::copy_file(test_keystores().theirs / "enclaves" / "controller-left" / f,
                  ks / "enclaves" / "controller-left" / f, fs::copy_options::overwrite_existing);
  }
  expect_refused(duo::test::run(controller(ks), 30s), "cert.pem");
  fs::remove_all(ks);
}

TEST_F(IdentityAtStartTest, AnIdentityNotAllowedItsOwnTopicsIsRefused) {
  expect_refused(duo::test::run(controller(test_keystores().ours, "monitor"), 30s),
                 "identity monitor may not publish rt/duo/left/");
}

TEST_F(IdentityAtStartTest, ADiscoveryServerProfileIsRefused) {
  auto argv = controller(test_keystores().ours);
  argv.insert(argv.end(),
              {"--dds-profile", std::string(DUO_SOURCE_DIR) + "/deploy/dds/discovery-client.xml"});
  expect_refused(duo::test::run(argv, 30s), "Fast DDS 2.9 cannot secure");
}

TEST_F(IdentityAtStartTest, WithoutSecurityEveryProgramSaysSoOnce) {
  // Two participants (the node's and its raw writer's), one warning.
  const auto r = duo::test::run(
      {duo::test::bin("duo"), "topic", "pub", "/identity_test/torque", "duo_msgs/msg/WheelTorque",
       "--times", "1", "--domain", std::to_string(lease.id())},
      30s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string said = "DDS Security is OFF";
  const auto first = r.err.find(said);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(said, first + 1), std::string::npos) << r.err;
}

}  // namespace
