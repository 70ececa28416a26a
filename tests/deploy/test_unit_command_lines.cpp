// Each unit's ExecStart is a command line its program accepts: run as written, with the
// installed files (/etc/duo/*) replaced by the tree's defaults (deploy/config) and
// --print-config added, so that the program reads and checks everything and exits before it
// opens a port or joins the domain. A renamed option or config key fails here, not on the Pi.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "duo/test/process.hpp"
#include "scratch_root.hpp"

#ifndef DUO_BUILT_PROGRAMS
#error "DUO_BUILT_PROGRAMS must be defined by the build"
#endif

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

//! The ExecStart of `unit` for the left robot, runnable from the build tree.
std::vector<std::string> build_tree_command(const duo::test::UnitFile& unit) {
  std::istringstream in(unit.last("Service", "ExecStart"));
  std::vector<std::string> argv;
  for (std::string word; in >> word;) {
    if (const auto at = word.find("%i"); at != std::string::npos) word.replace(at, 2, "left");
    if (word.rfind("/usr/bin/", 0) == 0) {
      word = duo::test::bin(fs::path(word).filename());
    } else if (word == "/etc/duo/scenario.yaml") {
      // The operator installs the scenario the missions run; any of the tree's will do.
      word = std::string(DUO_SOURCE_DIR) + "/scenarios/open-3.yaml";
    } else if (word.rfind("/etc/duo/", 0) == 0) {
      word = std::string(DUO_SOURCE_DIR) + "/deploy/config/" + fs::path(word).filename().string();
    }
    argv.push_back(word);
  }
  argv.push_back("--print-config");
  return argv;
}

class CommandLine : public ::testing::TestWithParam<std::string> {};

TEST_P(CommandLine, IsAcceptedByItsProgram) {
  const std::string program = fs::path(GetParam()).stem().string();  // duo-bridge@ -> ...
  const std::string name = program.substr(0, program.find('@'));
  // A robot-only build has no duo-planner: its unit's command line is checked where it is built.
  if (std::string("," DUO_BUILT_PROGRAMS ",").find("," + name + ",") == std::string::npos) {
    GTEST_SKIP() << name << " is not built in this configuration";
  }
  const auto unit = duo::test::deploy_unit(GetParam());
  const auto argv = build_tree_command(unit);
  ASSERT_EQ(argv.front(), duo::test::bin(name)) << "the unit runs another program";
  const auto r = duo::test::run(argv, 60s);
  std::string shown;
  for (const auto& a : argv) shown += a + " ";
  EXPECT_EQ(r.exit_code, 0) << shown << "\n" << r.out << r.err;
  EXPECT_FALSE(r.out.empty()) << shown;
}

INSTANTIATE_TEST_SUITE_P(DeploySystemd, CommandLine,
                         ::testing::Values("duo-bridge@.service", "duo-controller@.service",
                                           "duo-localizer@.service", "duo-planner.service"),
                         [](const auto& info) {
                           std::string s = info.param;
                           return s.substr(0, s.find_first_of("@.")).replace(3, 1, "_");
                         });

}  // namespace
