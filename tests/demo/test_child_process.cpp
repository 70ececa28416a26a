// The demo's children: both streams in the log, stdout lines handed on, exit codes and peak
// RSS from wait4, SIGTERM then SIGKILL for a child that ignores SIGTERM, one child at a time.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "demo/child_process.hpp"
#include "duo/test/wait.hpp"

namespace duo::cli::demo {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class DemoChildTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("duo-demo-child-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  fs::path dir_;
};

TEST_F(DemoChildTest, LogsBothStreamsAndReportsTheExitCodeAndPeakMemory) {
  ChildProcess c("sh", {"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, dir_ / "sh.log");
  const auto e = c.wait(10s);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, 3);
  EXPECT_GT(e->max_rss_mb, 0.1);  // a shell needs more than 100 kB
  EXPECT_LT(e->max_rss_mb, 100.0);
  const std::string log = slurp(dir_ / "sh.log");
  EXPECT_NE(log.find("out\n"), std::string::npos) << log;
  EXPECT_NE(log.find("err\n"), std::string::npos) << log;
}

TEST_F(DemoChildTest, HandsOnStdoutLinesAndStillLogsThem) {
  std::mutex m;
  std::vector<std::string> lines;
  {
    ChildProcess c("sh", {"/bin/sh", "-c", "echo 'pty left /dev/pts/9'; printf ready"},
                   dir_ / "sh.log", [&](const std::string& l) {
                     std::lock_guard lock(m);
                     lines.push_back(l);
                   });
    ASSERT_TRUE(c.wait(10s).has_value());
  }
  const std::vector<std::string> expected = {"pty left /dev/pts/9",
                                             "ready"};  // a last line without \n too
  EXPECT_EQ(lines, expected);
  EXPECT_EQ(slurp(dir_ / "sh.log"), "pty left /dev/pts/9\nready");
}

TEST_F(DemoChildTest, KilledChildReports128PlusTheSignal) {
  ChildProcess c("sleep", {"/bin/sleep", "30"}, dir_ / "sleep.log");
  EXPECT_TRUE(c.running());
  c.signal(SIGTERM);
  const auto e = c.wait(10s);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, 128 + SIGTERM);
}

TEST_F(DemoChildTest, StopAllKillsAChildThatIgnoresSigterm) {
  // The shell writes its mark once the trap is in place, so the SIGTERM is sure to be ignored.
  ChildProcess stubborn("stubborn",
                        {"/bin/sh", "-c", "trap '' TERM; echo armed; while :; do sleep 0.05; done"},
                        dir_ / "stubborn.log");
  ChildProcess polite("polite", {"/bin/sleep", "30"}, dir_ / "polite.log");
  ASSERT_TRUE(test::wait_until(
      [&] { return slurp(dir_ / "stubborn.log").find("armed") != std::string::npos; }, 10s));
  stop_all({&stubborn, &polite}, 300ms);
  ASSERT_TRUE(stubborn.exit().has_value());
  ASSERT_TRUE(polite.exit().has_value());
  EXPECT_EQ(stubborn.exit()->code, 128 + SIGKILL);
  EXPECT_EQ(polite.exit()->code, 128 + SIGTERM);
}

TEST_F(DemoChildTest, StopAllSignalsTheNextChildOnlyOnceTheOneBeforeHasEnded) {
  // The consumer takes a while to shut down (a bridge releasing its wheels); the producer (the
  // simulator) must still be there until it has: each child notes its SIGTERM in one file.
  const fs::path order = dir_ / "order.log";
  const auto child = [&](const std::string& name, const std::string& on_term) {
    return std::vector<std::string>{"/bin/sh", "-c",
                                    "trap '" + on_term + "echo " + name + " >> " + order.string() +
                                        "; exit 0' TERM; echo armed; while :; do sleep 0.05; done"};
  };
  ChildProcess consumer("consumer", child("consumer", "sleep 0.3; "), dir_ / "consumer.log");
  ChildProcess producer("producer", child("producer", ""), dir_ / "producer.log");
  for (const char* log : {"consumer.log", "producer.log"}) {
    ASSERT_TRUE(test::wait_until(
        [&] { return slurp(dir_ / log).find("armed") != std::string::npos; }, 10s));
  }
  stop_all({&consumer, &producer}, 5s);
  EXPECT_EQ(consumer.exit()->code, 0);
  EXPECT_EQ(producer.exit()->code, 0);
  EXPECT_EQ(slurp(order), "consumer\nproducer\n");
}

TEST_F(DemoChildTest, RefusesAProgramThatIsNotThereNamingIt) {
  try {
    ChildProcess c("sim", {(dir_ / "duo-sim").string()}, dir_ / "sim.log");
    FAIL() << "started a missing program";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("duo-sim"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::cli::demo
