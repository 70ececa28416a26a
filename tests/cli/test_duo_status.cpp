// `duo status` against the duo on the simulator, each program its own process on a test domain
// (duo-sim, two duo-bridge, two duo-controller; tests/support's DuoOnSim): once, it shows both
// bridges running and exits 0; with --watch (not a terminal: plain blocks) it marks a bridge
// killed with SIGKILL within 2 s; once again, the killed bridge is MISSING and the exit is 1.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "duo/test/duo_on_sim.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

duo::test::DuoOnSimOptions open3() {
  duo::test::DuoOnSimOptions o;
  o.scenario = fs::path(DUO_SOURCE_DIR) / "scenarios" / "open-3.yaml";
  return o;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

//! The line for `label` `robot` ("bridge", "left") in `screen`, "" when there is none.
std::string line_of(const std::string& screen, const std::string& label, const std::string& robot) {
  for (const auto& l : lines_of(screen)) {
    if (l.rfind(label + " ", 0) == 0 && l.find(" " + robot + " ") != std::string::npos) return l;
  }
  return "";
}

//! The complete blocks of a `--watch` output (each from its "--- duo status" to its summary).
std::vector<std::string> blocks_of(const std::string& out) {
  std::vector<std::string> blocks;
  std::string block;
  bool in_block = false;
  for (const auto& l : lines_of(out)) {
    if (l.rfind("--- duo status on domain ", 0) == 0) {
      in_block = true;
      block.clear();
    }
    if (!in_block) continue;
    block += l + "\n";
    if (l.rfind("ok: ", 0) == 0 || l.find(" problem") != std::string::npos) {
      blocks.push_back(block);
      in_block = false;
    }
  }
  return blocks;
}

//! What `screen`'s bridge line of `robot` says after the robot's name ("" when there is none).
std::string bridge_says(const std::string& screen, const std::string& robot) {
  const std::string line = line_of(screen, "bridge", robot);
  const auto at = line.find(" " + robot + " ");
  if (at == std::string::npos) return "";
  const auto text = line.find_first_not_of(' ', at + robot.size() + 1);
  return text == std::string::npos ? "" : line.substr(text);
}

//! Whether `screen` shows `robot`'s bridge fresh and running (not "STALE ..., was running").
bool running(const std::string& screen, const std::string& robot) {
  return bridge_says(screen, robot).rfind("running  cycle ", 0) == 0;
}

//! Whether `screen` marks `robot`'s bridge STALE or MISSING.
bool marked(const std::string& screen, const std::string& robot) {
  const std::string says = bridge_says(screen, robot);
  return says.rfind("STALE ", 0) == 0 || says.rfind("MISSING ", 0) == 0;
}

TEST(DuoStatusTest, OnceShowsBothBridgesRunningAndExitsZero) {
  duo::test::DuoOnSim duo("duo-status-once", open3());
  duo::test::RunResult r;
  // The stack comes up on its own time: ask again until both bridges say running.
  ASSERT_TRUE(duo::test::wait_until(
      [&] {
        r = duo.duo({"status", "--wait", "1"}, 30s);
        return r.exit_code == 0 && running(r.out, "left") && running(r.out, "right");
      },
      60s, 0ms))
      << r.exit_code << "\n"
      << r.out << r.err << duo.err_of_all();
  EXPECT_THAT(r.out, HasSubstr("duo status on domain " + std::to_string(duo.domain()) +
                               ", heard over 1 s\n"));
  EXPECT_THAT(line_of(r.out, "bridge", "left"), HasSubstr("Hz, period p99 "));
  EXPECT_THAT(r.out, HasSubstr("servo 1 left_wheel"));
  EXPECT_THAT(r.out, HasSubstr("hardware errors: none"));
  EXPECT_THAT(line_of(r.out, "controller", "right"),
              HasSubstr("right  idle (no plan yet)  mrac  plan 0  error "));
  // No localiser runs on the simulator (it publishes the poses), no planner, no mission.
  EXPECT_EQ(line_of(r.out, "localizer", "left"),
            "localizer  left   MISSING (no /duo/left/localizer_status)");
  EXPECT_THAT(r.out, HasSubstr("planner           not seen (nothing serves /duo/plan)"));
  EXPECT_THAT(r.out, HasSubstr("mission           none (nothing on /duo/mission)"));
  // Both agents' offsets measured (one machine's clock: small, whatever its sign).
  for (const std::string robot : {"left", "right"}) {
    EXPECT_THAT(line_of(r.out, "clock", robot),
                ::testing::MatchesRegex("clock +" + robot +
                                        " +bridge [-+][0-9]+\\.[0-9]+ ms \\(\\+-[0-9.]+ ms\\) "
                                        " controller [-+][0-9]+\\.[0-9]+ ms \\(\\+-[0-9.]+ ms\\)"))
        << r.out;
  }
  EXPECT_THAT(r.out, HasSubstr("ok: every bridge and controller heard\n"));
  EXPECT_THAT(r.out, Not(HasSubstr("\x1b[")));
}

TEST(DuoStatusTest, WatchMarksAKilledBridgeWithinTwoSeconds) {
  duo::test::DuoOnSim duo("duo-status-watch", open3());
  duo::test::Process watch(
      {duo::test::bin("duo"), "status", "--watch", "--domain", std::to_string(duo.domain())});
  const auto last_block = [&] {
    const auto blocks = blocks_of(watch.out());
    return blocks.empty() ? std::string() : blocks.back();
  };
  ASSERT_TRUE(duo::test::wait_until(
      [&] { return running(last_block(), "left") && running(last_block(), "right"); }, 60s, 20ms))
      << watch.out() << watch.err() << duo.err_of_all();
  EXPECT_THAT(watch.out(), Not(HasSubstr("\x1b[")));  // not a terminal: no escape codes

  const std::size_t before_kill = watch.out().size();
  duo.bridge("right")->signal(SIGKILL);
  const auto blocks_since_kill = [&] { return blocks_of(watch.out().substr(before_kill)); };
  EXPECT_TRUE(duo::test::wait_until(
      [&] {
        const auto blocks = blocks_since_kill();
        return std::any_of(blocks.begin(), blocks.end(),
                           [](const std::string& b) { return marked(b, "right"); });
      },
      2s, 20ms))
      << watch.out().substr(before_kill);
  // The left one stays running (a block or two may show every source stale just after the kill
  // on a loaded machine: docs/operations.md).
  EXPECT_TRUE(duo::test::wait_until(
      [&] {
        const auto blocks = blocks_since_kill();
        return !blocks.empty() && marked(blocks.back(), "right") &&
               running(blocks.back(), "left") &&
               blocks.back().find("\n1 problem: bridge right STALE\n") != std::string::npos;
      },
      10s, 20ms))
      << watch.out().substr(before_kill);

  watch.signal(SIGINT);
  EXPECT_EQ(watch.wait(10s), 0) << watch.err();

  // A fresh look has never heard the killed bridge: MISSING, and exit 1. (Asked again until it
  // hears every other program: a loaded machine can take longer than the 1 s window to
  // discover them all.)
  duo::test::RunResult once;
  EXPECT_TRUE(duo::test::wait_until(
      [&] {
        once = duo.duo({"status", "--wait", "1"}, 30s);
        return once.out.find("\n1 problem: ") != std::string::npos;
      },
      60s, 0ms))
      << once.out << once.err;
  EXPECT_EQ(once.exit_code, 1) << once.out << once.err;
  EXPECT_EQ(line_of(once.out, "bridge", "right"),
            "bridge     right  MISSING (no /duo/right/bridge_status)");
  EXPECT_TRUE(running(once.out, "left")) << once.out;
  EXPECT_THAT(once.out, HasSubstr("1 problem: bridge right MISSING\n"));
}

TEST(DuoStatusTest, ABadWaitIsRefusedWithOneLine) {
  const auto r = duo::test::run({duo::test::bin("duo"), "status", "--wait", "0"}, 10s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--wait"));
}

}  // namespace
