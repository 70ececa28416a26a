// Which keystore and identity a process uses (duo/common/dds_security.hpp): --security, else
// DUO_SECURITY, else the machine's file, else off; "off" wins over what comes later; the
// identity is --identity's, else the program's role.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "duo/common/dds_security.hpp"
#include "duo/common/machine_environment.hpp"

namespace {

namespace fs = std::filesystem;

class SecurityResolution : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() / ("duo-env-security-" + std::to_string(::getpid()));
    ::setenv(duo::app::kMachineEnvironmentVariable, file_.c_str(), 1);
    ::unsetenv("DUO_SECURITY");
  }
  void TearDown() override {
    fs::remove(file_);
    ::unsetenv("DUO_SECURITY");
    ::unsetenv(duo::app::kMachineEnvironmentVariable);
    duo::app::set_dds_security(std::nullopt);
    duo::app::set_default_identity("");
  }
  void machine(const std::string& text) { std::ofstream(file_) << text; }
  fs::path file_;
};

TEST_F(SecurityResolution, FlagThenEnvironmentThenMachineFileThenOff) {
  EXPECT_FALSE(duo::app::resolve_dds_security(std::nullopt, ""));  // no file at all
  machine("DUO_SECURITY=\n");
  EXPECT_FALSE(duo::app::resolve_dds_security(std::nullopt, ""));  // empty: unset
  machine("DUO_SECURITY=/etc/duo/keystore\n");
  auto s = duo::app::resolve_dds_security(std::nullopt, "");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->keystore, "/etc/duo/keystore");
  EXPECT_EQ(s->source, file_.string());
  ::setenv("DUO_SECURITY", "/env/ks", 1);
  s = duo::app::resolve_dds_security(std::nullopt, "");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->keystore, "/env/ks");
  EXPECT_EQ(s->source, "DUO_SECURITY");
  s = duo::app::resolve_dds_security(std::string("/flag/ks"), "monitor");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->keystore, "/flag/ks");
  EXPECT_EQ(s->source, "--security");
  EXPECT_EQ(s->identity, "monitor");
}

TEST_F(SecurityResolution, OffTurnsItOffOverWhatComesLater) {
  machine("DUO_SECURITY=/etc/duo/keystore\n");
  ::setenv("DUO_SECURITY", "/env/ks", 1);
  EXPECT_FALSE(duo::app::resolve_dds_security(std::string("off"), ""));
  ::setenv("DUO_SECURITY", "off", 1);
  EXPECT_FALSE(duo::app::resolve_dds_security(std::nullopt, ""));
  ::unsetenv("DUO_SECURITY");
  machine("DUO_SECURITY=off\n");
  EXPECT_FALSE(duo::app::resolve_dds_security(std::nullopt, ""));
}

TEST_F(SecurityResolution, TheIdentityIsTheFlagsElseTheProgramsRole) {
  duo::app::set_dds_security(duo::app::resolve_dds_security(std::string("/ks"), ""));
  EXPECT_EQ(duo::app::dds_security()->identity, "");  // no role yet: the middleware refuses
  duo::app::set_default_identity("bridge-left");
  EXPECT_EQ(duo::app::dds_security()->identity, "bridge-left");
  EXPECT_EQ(duo::app::describe_security(duo::app::dds_security()),
            "identity bridge-left from /ks (from --security)");
  duo::app::set_dds_security(duo::app::resolve_dds_security(std::string("/ks"), "operator"));
  EXPECT_EQ(duo::app::dds_security()->identity, "operator");
  EXPECT_EQ(duo::app::describe_security(std::nullopt), "off");
}

TEST_F(SecurityResolution, ABadMachineFileIsNamed) {
  machine("DUO_SECURITY /etc/duo/keystore\n");
  EXPECT_THROW(duo::app::resolve_dds_security(std::nullopt, ""), std::invalid_argument);
}

}  // namespace
