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

//! "duo-bridge" for "duo-bridge@.service".
std::string program_of(const std::string& unit) {
  const std::string stem = fs::path(unit).stem().string();
  return stem.substr(0, stem.find('@'));
}

//! A robot-only build has no duo-planner: its unit is checked where the planner is built.
bool is_built(const std::string& program) {
  return std::string("," DUO_BUILT_PROGRAMS ",").find("," + program + ",") != std::string::npos;
}

class CommandLine : public ::testing::TestWithParam<std::string> {};

TEST_P(CommandLine, IsAcceptedByItsProgram) {
  const std::string name = program_of(GetParam());
  if (!is_built(name)) GTEST_SKIP() << name << " is not built in this configuration";
  const auto unit = duo::test::deploy_unit(GetParam());
  const auto argv = build_tree_command(unit);
  ASSERT_EQ(argv.front(), duo::test::bin(name)) << "the unit runs another program";
  const auto r = duo::test::run(argv, 60s);
  std::string shown;
  for (const auto& a : argv) shown += a + " ";
  EXPECT_EQ(r.exit_code, 0) << shown << "\n" << r.out << r.err;
  EXPECT_FALSE(r.out.empty()) << shown;
}

//! The ELF's GNU_STACK flags as readelf shows them ("RW", "RWE"), or "" when it has none.
std::string stack_flags(const std::string& readelf, const std::string& elf) {
  const auto r = duo::test::run({readelf, "-lW", elf}, 60s);
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (!w.empty() && w[0] == "GNU_STACK" && w.size() >= 7) return w[6];
  }
  return "";
}

TEST_P(CommandLine, LoadsNoLibraryThatNeedsAnExecutableStack) {
  // MemoryDenyWriteExecute= (every unit) refuses to make the stack executable, so a program
  // loading such a library would not start at all.
  const std::string name = program_of(GetParam());
  if (!is_built(name)) GTEST_SKIP() << name << " is not built in this configuration";
  const auto ldd = duo::test::find_program("ldd");
  const auto readelf = duo::test::find_program("readelf");
  if (!ldd || !readelf) GTEST_SKIP() << "ldd or readelf not found on PATH: stacks not checked";
  ASSERT_TRUE(duo::test::deploy_unit(GetParam()).last("Service", "MemoryDenyWriteExecute") ==
              "yes");
  const auto libs = duo::test::run({*ldd, duo::test::bin(name)}, 60s);
  ASSERT_EQ(libs.exit_code, 0) << libs.out << libs.err;
  std::vector<std::string> elves{duo::test::bin(name)};
  std::istringstream lines(libs.out);
  for (std::string line; std::getline(lines, line);) {
    const auto slash = line.find(" /");  // "libx.so.1 => /usr/lib/.../libx.so.1 (0x...)"
    if (slash == std::string::npos) continue;
    elves.push_back(line.substr(slash + 1, line.find(' ', slash + 1) - slash - 1));
  }
  EXPECT_GT(elves.size(), 3u) << libs.out;
  for (const auto& elf : elves) {
    EXPECT_EQ(stack_flags(*readelf, elf).find('E'), std::string::npos) << elf;
  }
}

INSTANTIATE_TEST_SUITE_P(DeploySystemd, CommandLine,
                         ::testing::Values("duo-bridge@.service", "duo-controller@.service",
                                           "duo-localizer@.service", "duo-planner.service"),
                         [](const auto& info) {
                           std::string s = info.param;
                           return s.substr(0, s.find_first_of("@.")).replace(3, 1, "_");
                         });

}  // namespace
