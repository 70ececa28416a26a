// Which domain and DDS profile a program uses when its command line does not say: the
// environment, then the machine's /etc/duo/environment (machine_environment.hpp), parsed as
// systemd parses an EnvironmentFile.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "duo/common/app.hpp"
#include "duo/common/dds_profile.hpp"
#include "duo/common/machine_environment.hpp"

namespace {

namespace fs = std::filesystem;
using duo::app::parse_environment_file;

TEST(EnvironmentFile, ParsesSystemdLines) {
  const auto env = parse_environment_file(
      "# a comment\n"
      "; another\n"
      "\n"
      "DUO_DOMAIN_ID=7\n"
      "  SPACED  =  value with spaces  \n"
      "DOUBLE=\"/etc/duo/dds/a b.xml\"\n"
      "SINGLE='no \\escapes'\n"
      "ESCAPED=\"say \\\"hi\\\"\"\n"
      "HASH=1 # not a comment, as systemd\n"
      "EMPTY=\n"
      "TWICE=first\n"
      "TWICE=second\n",
      "test-env");
  EXPECT_EQ(env.at("DUO_DOMAIN_ID"), "7");
  EXPECT_EQ(env.at("SPACED"), "value with spaces");
  EXPECT_EQ(env.at("DOUBLE"), "/etc/duo/dds/a b.xml");
  EXPECT_EQ(env.at("SINGLE"), "no \\escapes");
  EXPECT_EQ(env.at("ESCAPED"), "say \"hi\"");
  EXPECT_EQ(env.at("HASH"), "1 # not a comment, as systemd");
  EXPECT_EQ(env.at("EMPTY"), "");
  EXPECT_EQ(env.at("TWICE"), "second");
  EXPECT_EQ(env.size(), 8u);
}

TEST(EnvironmentFile, RefusesWhatIsNoAssignmentNamingTheLine) {
  for (const char* bad :
       {"just words", "=value", "1KEY=x", "KEY WITH SPACE=x", "Q=\"open", "Q='a'b", "export X=1"}) {
    try {
      parse_environment_file(std::string("OK=1\n") + bad + "\n", "/etc/duo/environment");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("/etc/duo/environment:2: expected KEY=VALUE"), std::string::npos) << what;
    }
  }
}

// Each test sets the variables it needs and a machine file of its own.
class Resolution : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() / ("duo-env-" + std::to_string(::getpid()));
    ::setenv(duo::app::kMachineEnvironmentVariable, file_.c_str(), 1);
    for (const char* v : {"DUO_DDS_PROFILE", "DUO_DOMAIN_ID", "ROS_DOMAIN_ID"}) ::unsetenv(v);
  }
  void TearDown() override {
    fs::remove(file_);
    for (const char* v : {"DUO_DDS_PROFILE", "DUO_DOMAIN_ID", "ROS_DOMAIN_ID"}) ::unsetenv(v);
    ::unsetenv(duo::app::kMachineEnvironmentVariable);
  }
  void machine(const std::string& text) { std::ofstream(file_) << text; }
  fs::path file_;
};

TEST_F(Resolution, ProfileFlagThenEnvironmentThenMachineFileThenNone) {
  EXPECT_FALSE(duo::app::resolve_dds_profile(std::nullopt));  // no file at all
  machine("DUO_DOMAIN_ID=3\n");
  EXPECT_FALSE(duo::app::resolve_dds_profile(std::nullopt));  // a file without the line
  machine("DUO_DDS_PROFILE=\n");
  EXPECT_FALSE(duo::app::resolve_dds_profile(std::nullopt));  // empty: unset
  machine("# the machine's\nDUO_DDS_PROFILE=\"/etc/duo/dds/lan.xml\"\n");
  auto p = duo::app::resolve_dds_profile(std::nullopt);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->path, "/etc/duo/dds/lan.xml");
  EXPECT_EQ(p->source, file_.string());
  ::setenv("DUO_DDS_PROFILE", "/env.xml", 1);
  p = duo::app::resolve_dds_profile(std::nullopt);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->path, "/env.xml");
  EXPECT_EQ(p->source, "DUO_DDS_PROFILE");
  p = duo::app::resolve_dds_profile(std::string("/flag.xml"));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->path, "/flag.xml");
  EXPECT_EQ(p->source, "--dds-profile");
  EXPECT_EQ(duo::app::describe(p), "/flag.xml (from --dds-profile)");
  EXPECT_EQ(duo::app::describe(std::nullopt), "none (Fast DDS's defaults)");
}

TEST_F(Resolution, DomainFlagThenDuoThenRosThenMachineFileThenZero) {
  EXPECT_EQ(duo::app::resolve_domain(std::nullopt), 0);
  machine("DUO_DOMAIN_ID=42\n");
  EXPECT_EQ(duo::app::resolve_domain(std::nullopt), 42);
  ::setenv("ROS_DOMAIN_ID", "7", 1);
  EXPECT_EQ(duo::app::resolve_domain(std::nullopt), 7);
  ::setenv("DUO_DOMAIN_ID", "12", 1);
  EXPECT_EQ(duo::app::resolve_domain(std::nullopt), 12);
  EXPECT_EQ(duo::app::resolve_domain(3), 3);
}

TEST_F(Resolution, ABadMachineFileIsNamedNeverASilentDefault) {
  machine("DUO_DOMAIN_ID=banana\n");
  try {
    duo::app::resolve_domain(std::nullopt);
    ADD_FAILURE() << "accepted DUO_DOMAIN_ID=banana";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              file_.string() + ": DUO_DOMAIN_ID='banana' is not a DDS domain id (0-232)");
  }
  machine("DUO_DDS_PROFILE /etc/duo/dds/lan.xml\n");
  EXPECT_THROW(duo::app::resolve_dds_profile(std::nullopt), std::invalid_argument);
  // A directory where the file should be cannot be read: named, not skipped.
  fs::remove(file_);
  fs::create_directory(file_);
  try {
    duo::app::resolve_dds_profile(std::nullopt);
    ADD_FAILURE() << "read a directory";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  fs::remove(file_);
}

TEST(MachineEnvironment, PathIsTheVariableElseEtcDuo) {
  ::unsetenv(duo::app::kMachineEnvironmentVariable);
  EXPECT_EQ(duo::app::machine_environment_path(), "/etc/duo/environment");
  ::setenv(duo::app::kMachineEnvironmentVariable, "/tmp/x", 1);
  EXPECT_EQ(duo::app::machine_environment_path(), "/tmp/x");
  ::unsetenv(duo::app::kMachineEnvironmentVariable);
}

}  // namespace
