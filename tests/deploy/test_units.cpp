// systemd's own checks of deploy/systemd, offline (no systemd as PID 1 needed): `systemd-analyze
// verify` on every unit file found there (a new unit is verified without touching this file),
// the exposure score of every service, and what `systemctl enable duo-robot@left.target` does.

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <memory>

#include "duo/test/process.hpp"
#include "scratch_root.hpp"

namespace {

namespace fs = std::filesystem;
using duo::test::UnitFile;
using namespace std::chrono_literals;

// The security exposure (0 safe ... 10 unsafe) each service must stay within, in the tenths
// `systemd-analyze security --threshold=` counts in: 2.5. systemd 252 scores ours 1.4 to 1.7
// (docs/deploy.md, "Hardening"); the margin is for another systemd's weights, not for a sandbox
// setting dropped.
constexpr const char* kMaxExposureTenths = "25";

class SystemdAnalyze : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (const auto found = duo::test::find_program("systemd-analyze")) {
      analyze_ = *found;
      root_ = std::make_unique<duo::test::ScratchRoot>();
    }
  }
  static void TearDownTestSuite() { root_.reset(); }
  void SetUp() override {
    if (analyze_.empty()) GTEST_SKIP() << "systemd-analyze not found on PATH: units not verified";
  }
  static duo::test::RunResult analyze(const std::string& command,
                                      const std::vector<std::string>& args) {
    std::vector<std::string> argv{analyze_, command, "--root=" + root_->path().string()};
    argv.insert(argv.end(), args.begin(), args.end());
    return duo::test::run(argv, 60s);
  }
  static std::string analyze_;
  static std::unique_ptr<duo::test::ScratchRoot> root_;
};
std::string SystemdAnalyze::analyze_;
std::unique_ptr<duo::test::ScratchRoot> SystemdAnalyze::root_;

class EveryUnit : public SystemdAnalyze, public ::testing::WithParamInterface<UnitFile> {};

TEST_P(EveryUnit, SystemdAnalyzeVerifyIsSilent) {
  // A template is verified as the left robot's instance. verify exits 0 on some faults (an
  // out-of-range priority, an unknown key are "ignoring" warnings): anything it says fails.
  const auto name = GetParam().instance_name("left");
  const auto r = analyze("verify", {name});
  EXPECT_EQ(r.exit_code, 0) << name << ":\n" << r.out << r.err;
  EXPECT_EQ(r.out + r.err, "") << name;
}

std::string test_name(const ::testing::TestParamInfo<UnitFile>& info) {
  std::string s = info.param.name();
  for (auto& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

INSTANTIATE_TEST_SUITE_P(DeploySystemd, EveryUnit, ::testing::ValuesIn(duo::test::deploy_units()),
                         test_name);

TEST_F(SystemdAnalyze, EveryServiceIsExposedAtMostTheThreshold) {
  int services = 0;
  for (const auto& unit : duo::test::deploy_units()) {
    if (unit.type() != "service") continue;
    ++services;
    const auto name = unit.instance_name("left");
    const auto r = analyze(
        "security",
        {"--offline=true", std::string("--threshold=") + kMaxExposureTenths, "--no-pager", name});
    EXPECT_EQ(r.exit_code, 0) << name << " is exposed above " << kMaxExposureTenths << " tenths"
                              << ":\n"
                              << r.out << r.err;
    EXPECT_NE(r.out.find("Overall exposure level for " + name), std::string::npos)
        << r.out << r.err;
  }
  EXPECT_GE(services, 5);
}

// `systemctl --root=` edits the links offline, as on the Pi, without a running systemd.
class SystemctlEnable : public SystemdAnalyze {
 protected:
  void SetUp() override {
    SystemdAnalyze::SetUp();
    if (IsSkipped()) return;
    const auto found = duo::test::find_program("systemctl");
    if (!found) GTEST_SKIP() << "systemctl not found on PATH: enabling not checked";
    systemctl_ = *found;
  }
  duo::test::RunResult systemctl(const std::string& verb, const std::string& unit) {
    return duo::test::run({systemctl_, "--root=" + root_->path().string(), verb, unit}, 60s);
  }
  std::string systemctl_;
};

TEST_F(SystemctlEnable, TheRobotTargetIsTheOneSwitch) {
  const fs::path link =
      root_->path() / "etc/systemd/system/multi-user.target.wants/duo-robot@left.target";
  const auto enabled = systemctl("enable", "duo-robot@left.target");
  ASSERT_EQ(enabled.exit_code, 0) << enabled.out << enabled.err;
  ASSERT_TRUE(fs::is_symlink(link)) << enabled.out << enabled.err;
  EXPECT_EQ(fs::read_symlink(link), "/lib/systemd/system/duo-robot@.target");
  // The robot's programs come with the target's Wants=, nothing else is linked.
  int links = 0;
  for (const auto& e : fs::recursive_directory_iterator(root_->path() / "etc/systemd/system")) {
    if (e.is_symlink() && e.path().filename().string().rfind("duo-", 0) == 0) ++links;
  }
  EXPECT_EQ(links, 1);
  const auto disabled = systemctl("disable", "duo-robot@left.target");
  EXPECT_EQ(disabled.exit_code, 0) << disabled.out << disabled.err;
  EXPECT_FALSE(fs::exists(fs::symlink_status(link)));
}

TEST_F(SystemctlEnable, TheTargetWithoutARobotIsRefused) {
  // No DefaultInstance=: the robot must be named.
  const auto r = systemctl("enable", "duo-robot@.target");
  EXPECT_NE(r.exit_code, 0) << r.out << r.err;
}

}  // namespace
