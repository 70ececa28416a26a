// The shipped DDS profiles (deploy/dds/) load through the profile selection and give the
// participant what they say; a profile that is missing or not Fast DDS XML ends a program at
// its start with one line (exit 2), whichever way it was named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "duo/common/dds_profile.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::DiscoveryProtocol_t;

const fs::path kProfiles = fs::path(DUO_SOURCE_DIR) / "deploy" / "dds";

// The last line of `text` that is not empty.
std::string last_line(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const auto start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1) + 1);
}

TEST(Profiles, EveryShippedProfileLoadsAndMakesTheParticipantItDescribes) {
  duo::test::DomainLease domain;
  const std::map<std::string, DiscoveryProtocol_t> shipped = {
      {"lan.xml", DiscoveryProtocol_t::SIMPLE},
      {"discovery-client.xml", DiscoveryProtocol_t::CLIENT},
      {"discovery-super-client.xml", DiscoveryProtocol_t::SUPER_CLIENT}};
  for (const auto& [file, protocol] : shipped) {
    SCOPED_TRACE(file);
    duo::app::set_dds_profile(duo::app::DdsProfile{(kProfiles / file).string(), "the test"});
    duo::services::Node node("profile_test", "/", domain.id());
    const auto participants =
        dds::DomainParticipantFactory::get_instance()->lookup_participants(domain.id());
    ASSERT_EQ(participants.size(), 1u);
    const auto& qos = participants.front()->get_qos();
    EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol, protocol);
    // Ours, not Fast DDS's built-in transports: SHM and UDPv4 with 4 MiB buffers.
    EXPECT_FALSE(qos.transport().use_builtin_transports);
    EXPECT_EQ(qos.transport().user_transports.size(), 2u);
    EXPECT_EQ(qos.transport().listen_socket_buffer_size, 4194304u);
    if (protocol != DiscoveryProtocol_t::SIMPLE) {
      // Multicast off: one unicast metatraffic locator of its own, no multicast one.
      EXPECT_TRUE(qos.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
      EXPECT_FALSE(qos.wire_protocol().builtin.metatrafficUnicastLocatorList.empty());
      const auto& servers = qos.wire_protocol().builtin.discovery_config.m_DiscoveryServers;
      ASSERT_EQ(servers.size(), 1u);
      std::ostringstream prefix;
      prefix << servers.front().guidPrefix;
      // What `fast-discovery-server -i 0` takes (duo-discovery.service).
      EXPECT_EQ(prefix.str(), "44.53.00.5f.45.50.52.4f.53.49.4d.41");
    }
  }
  duo::app::set_dds_profile(std::nullopt);
}

class BadProfile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("duo-bad-profile-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(broken()) << "<dds><profiles><participant profile_name=\"x\">\n";
    std::ofstream(foreign()) << "<?xml version=\"1.0\"?>\n<html><body/></html>\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path broken() const { return dir_ / "broken.xml"; }
  fs::path foreign() const { return dir_ / "foreign.xml"; }

  duo::test::RunResult talker(std::vector<std::string> args,
                              std::map<std::string, std::string> env = {}) {
    args.insert(args.begin(), {duo::test::bin("duo-example-talker"), "--domain",
                               std::to_string(domain_.id()), "--count", "1"});
    return duo::test::run(args, 20s, std::move(env));
  }
  //! A talker's stderr once it has its node (it then waits for a listener: it is killed).
  std::string started_talker(const std::string& profile) {
    duo::test::Process p({duo::test::bin("duo-example-talker"), "--domain",
                          std::to_string(domain_.id()), "--dds-profile", profile});
    EXPECT_TRUE(duo::test::wait_until(
        [&] { return p.err().find("waiting for a listener") != std::string::npos; }, 20s))
        << p.err();
    return p.err();
  }
  duo::test::DomainLease domain_;
  fs::path dir_;
};

TEST_F(BadProfile, NotFastDdsXmlIsRefusedWithOneLine) {
  for (const fs::path& file : {broken(), foreign()}) {
    const auto r = talker({"--dds-profile", file.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(last_line(r.err), "error: dds profile " + file.string() +
                                    " (from --dds-profile): not valid Fast DDS XML (Fast DDS's "
                                    "XMLPARSER lines say why)")
        << r.err;
    EXPECT_EQ(r.err.find("waiting for a listener"), std::string::npos) << "it went on:\n" << r.err;
  }
}

TEST_F(BadProfile, AMissingProfileIsNamedWithWhereItWasNamed) {
  const auto flag = talker({"--dds-profile", (dir_ / "none.xml").string()});
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_NE(flag.err.find("--dds-profile"), std::string::npos) << flag.err;
  EXPECT_NE(flag.err.find("no such file"), std::string::npos) << flag.err;

  const auto env = talker({}, {{"DUO_DDS_PROFILE", (dir_ / "none.xml").string()}});
  EXPECT_EQ(env.exit_code, 2);
  EXPECT_EQ(last_line(env.err), "error: dds profile " + (dir_ / "none.xml").string() +
                                    " (from DUO_DDS_PROFILE): no such file")
      << env.err;

  const fs::path machine = dir_ / "environment";
  std::ofstream(machine) << "DUO_DDS_PROFILE=" << (dir_ / "none.xml").string() << "\n";
  const auto file = talker({}, {{"DUO_ENVIRONMENT_FILE", machine.string()}});
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_EQ(last_line(file.err), "error: dds profile " + (dir_ / "none.xml").string() + " (from " +
                                     machine.string() + "): no such file")
      << file.err;
}

TEST_F(BadProfile, AProfileWithoutADefaultParticipantIsNamedInAWarning) {
  const fs::path named = dir_ / "named.xml";
  std::ofstream(named) << "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">"
                          "<profiles><participant profile_name=\"not_default\"><rtps>"
                          "<name>x</name></rtps></participant></profiles></dds>\n";
  const std::string err = started_talker(named.string());
  EXPECT_NE(err.find("dds profile " + named.string() +
                     " (from --dds-profile): changes nothing (does it mark a participant "
                     "profile is_default_profile=\"true\"?)"),
            std::string::npos)
      << err;
  // The shipped one does change it: no such warning.
  const std::string lan = started_talker((kProfiles / "lan.xml").string());
  EXPECT_NE(lan.find("DDS profile: "), std::string::npos) << lan;
  EXPECT_EQ(lan.find("changes nothing"), std::string::npos) << lan;
}

TEST_F(BadProfile, TheMachineFilesProfileIsUsedAndShown) {
  const fs::path machine = dir_ / "environment";
  const std::string lan = (kProfiles / "lan.xml").string();
  std::ofstream(machine) << "# test machine\nDUO_DDS_PROFILE=\"" << lan << "\"\n";
  const std::map<std::string, std::string> env = {{"DUO_ENVIRONMENT_FILE", machine.string()}};
  const auto shown = talker({"--print-config"}, env);
  EXPECT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("dds profile " + lan + " (from " + machine.string() + ")"),
            std::string::npos)
      << shown.out;
  // A flag wins over the machine's file (and the profile is logged once, with its source).
  duo::test::Process p({duo::test::bin("duo-example-talker"), "--domain",
                        std::to_string(domain_.id()), "--count", "1", "--dds-profile", lan},
                       env);
  ASSERT_TRUE(duo::test::wait_until(
      [&] { return p.err().find("waiting for a listener") != std::string::npos; }, 20s))
      << p.err();
  EXPECT_NE(p.err().find("DDS profile: " + lan + " (from --dds-profile)"), std::string::npos)
      << p.err();
}

}  // namespace
