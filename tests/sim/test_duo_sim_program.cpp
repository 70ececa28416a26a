// duo-sim as a program: bad input exits 2 with one line, SIGTERM stops it cleanly and removes
// its pty links, and the ground truth appears on DDS under the names of topics.md.

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

#include "duo/common/config.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/core/scenario.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/sim/params.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const fs::path kShared = DUO_SHARED_DIR;
const fs::path kLab8 = fs::path(DUO_SOURCE_DIR) / "scenarios" / "lab-8.yaml";

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("duo-sim-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(DuoSimProgramTest, EveryBadScenarioExitsTwoWithTheReadersOneLine) {
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(kShared / "scenarios" / "bad")) {
    if (entry.path().extension() != ".yaml") continue;
    ++seen;
    std::string expected;
    try {
      core::load_scenario(entry.path());
      ADD_FAILURE() << entry.path() << " was accepted by the reader";
      continue;
    } catch (const core::ScenarioError& e) {
      expected = std::string(e.what()) + "\n";
    }
    const auto r = test::run({test::bin("duo-sim"), entry.path().string(), "--net-length", "1.0",
                              "--duration", "0.01", "--speed", "max"},
                             20s);
    EXPECT_EQ(r.exit_code, 2) << entry.path() << "\n" << r.err;
    EXPECT_EQ(r.err, expected) << entry.path();
  }
  EXPECT_GE(seen, 5);
}

TEST(DuoSimProgramTest, AnAutoNetNeedsTheNetLength) {
  const auto r = test::run({test::bin("duo-sim"), kLab8.string(), "--duration", "0.01"}, 20s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--net-length"), std::string::npos) << r.err;
}

TEST(DuoSimProgramTest, RefusesBadOptionsWithExitTwo) {
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--speed", "fast"},
                                                {"--speed", "0"},
                                                {"--net-length", "0.1"},
                                                {"--net-length", "-1"},
                                                {"--duration", "nope"},
                                                {"--no-such-option"},
                                                {"--trace", "/nonexistent-dir/trace.jsonl"},
                                                // issue 13: accepted before, and then some
                                                {"--net-length", "10000"},  // 1e5 links
                                                {"--net-length", "nan"},
                                                {"--speed", "1e-9"},
                                                {"--speed", "1e308"},
                                                {"--duration", "nan"},
                                                {"--duration", "1e308"},
                                                {"--trace", "/tmp"},  // a directory
                                                {"--pty-dir", ""}}) {
    std::vector<std::string> argv{test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45",
                                  "--duration",         "0.01"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = test::run(argv, 20s);
    EXPECT_EQ(r.exit_code, 2) << extra[0] << " " << (extra.size() > 1 ? extra[1] : "") << "\n"
                              << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
  }
}

TEST(DuoSimProgramTest, TheRefusalsOfIssue13SayWhatIsWrongInOneLine) {
  const std::vector<std::string> base{test::bin("duo-sim"), kLab8.string(), "--duration", "0.01"};
  auto refusal = [&](std::vector<std::string> extra) {
    std::vector<std::string> argv = base;
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = test::run(argv, 20s);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    return r.err;
  };
  EXPECT_EQ(refusal({"--net-length", "10000"}),
            "error: --net-length: must be at most the map's diagonal (6.10328 m), got 10000 m\n");
  EXPECT_EQ(refusal({"--net-length", "1.45", "--speed", "1e-9"}),
            "error: --speed: must be in [0.01, 1000] or \"max\", got 1e-09\n");
  EXPECT_EQ(refusal({"--net-length", "1.45", "--trace", "/tmp"}),
            "error: duo-sim: --trace: /tmp: is a directory, not a file\n");
  // Raw bytes of an argument come back escaped.
  EXPECT_EQ(refusal({"--net-length", "1.45", "--speed", "fast\x1b[2J"}),
            "error: --speed: expected a number or \"max\", got 'fast\\x1B[2J'\n");
}

TEST(DuoSimProgramTest, ANetOfTooManyLinksIsRefusedBeforeTheWorldIsBuilt) {
  const fs::path dir = scratch("links");
  std::ofstream(dir / "sim.yaml") << "physics: {net: {link_length: 0.01}}\n";
  std::ofstream(dir / "wide.yaml") << R"(name: wide
map: {resolution: 0.1, size: [20.0, 20.0]}
objects: [{position: [10.0, 10.0]}]
start: {left: [1.0, 10.5, 0.0], right: [1.0, 9.5, 0.0]}
goal: {left: [19.0, 10.5, 0.0], right: [19.0, 9.5, 0.0]}
net: {length: auto}
)";
  const auto r = test::run({test::bin("duo-sim"), (dir / "wide.yaml").string(), "--net-length",
                            "20", "--duration", "0.01", "--config", (dir / "sim.yaml").string()},
                           20s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "error: a net of 20 m in links of 0.01 m (physics.net.link_length) would have 2000 "
            "links, more than the 1000 the simulator holds\n");
  fs::remove_all(dir);
}

TEST(DuoSimProgramTest, OurBadScenariosExitTwoWithTheReadersOneLine) {
  int seen = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(DUO_SOURCE_DIR) / "tests/core/scenarios/bad")) {
    ++seen;
    std::string expected;
    try {
      core::load_scenario(entry.path());
      ADD_FAILURE() << entry.path() << " was accepted by the reader";
      continue;
    } catch (const core::ScenarioError& e) {
      expected = std::string(e.what()) + "\n";
    }
    const auto r = test::run({test::bin("duo-sim"), entry.path().string(), "--net-length", "1.0",
                              "--duration", "0.01", "--speed", "max"},
                             20s);
    EXPECT_EQ(r.exit_code, 2) << entry.path() << "\n" << r.err;
    EXPECT_EQ(r.err, expected) << entry.path();
  }
  EXPECT_GE(seen, 9);
}

TEST(DuoSimProgramTest, ABadConfigIsRefusedWithOneLineAndExitTwo) {
  const fs::path dir = scratch("config");
  const std::string file = (dir / "bad.yaml").string();
  for (const auto& [yaml, expected] : std::vector<std::pair<std::string, std::string>>{
           {"physics:\n  robot: {rolling_resistance: 0.03, rolling_resistanse: 0.03}\n",
            "physics.robot.rolling_resistanse: unknown key (did you mean 'rolling_resistance'?)"},
           {"physics:\n  robot: {wheel_radius: 0.033}\n",  // the description's now
            "physics.robot.wheel_radius: unknown key"},
           {"rates: {pose: 5000}\n", "rates.pose: must be at most 1 / physics.step (1000 Hz)"},
           {"physics: {step: 0}\n", "physics.step: must be in (0, 0.01] s, got 0"}}) {
    std::ofstream(file) << yaml;
    const auto r = test::run({test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45",
                              "--duration", "0.01", "--config", file},
                             20s);
    EXPECT_EQ(r.exit_code, 2) << yaml;
    EXPECT_EQ(r.err, "error: " + file + ": " + expected + "\n");
  }
  std::ofstream(dir / "robot.yaml") << "robot: {mass: -1}\n";
  const auto r = test::run({test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45",
                            "--robot-description", (dir / "robot.yaml").string()},
                           20s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "error: " + (dir / "robot.yaml").string() + ": robot.mass: must be > 0 kg, got -1\n");
  fs::remove_all(dir);
}

TEST(DuoSimProgramTest, PrintConfigPrintsTheSimConfigAndTheRobotAndExitsZero) {
  const fs::path dir = scratch("print");
  std::ofstream(dir / "sim.yaml") << "physics: {robot: {rolling_resistance: 0.04}}\n";
  std::ofstream(dir / "robot.yaml") << "robot: {wheel_separation: 0.3}\n";
  const auto r =
      test::run({test::bin("duo-sim"), "--print-config", "--config", (dir / "sim.yaml").string(),
                 "--robot-description", (dir / "robot.yaml").string()},
                20s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto robot_at = r.out.find("\nrobot:\n");
  ASSERT_NE(robot_at, std::string::npos) << r.out;
  // Each part is a valid file of its own: the sim's config, then the robot description.
  const auto sim = config::read_text<SimConfig>(r.out.substr(0, robot_at + 1), "printed");
  EXPECT_DOUBLE_EQ(sim.physics.robot.rolling_resistance, 0.04);
  const auto robot =
      config::read_text<RobotDescription>(r.out.substr(robot_at + 1), "printed", "robot");
  EXPECT_DOUBLE_EQ(robot.wheel_separation, 0.3);
  EXPECT_DOUBLE_EQ(robot.mass, 1.43);
  fs::remove_all(dir);
}

TEST(DuoSimProgramTest, TheShippedConfigIsAccepted) {
  const fs::path config = fs::path(DUO_SOURCE_DIR) / "deploy" / "config" / "duo-sim.yaml";
  const auto r = test::run({test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45",
                            "--duration", "0.05", "--speed", "max", "--config", config.string()},
                           20s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(DuoSimProgramTest, StopsCleanlyOnSigtermAndRemovesItsPtyLinks) {
  test::DomainLease domain;
  const fs::path dir = scratch("sigterm");
  test::Process sim({test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45", "--pty-dir",
                     (dir / "pty").string(), "--domain", std::to_string(domain.id())});
  ASSERT_TRUE(test::wait_until([&] { return sim.out().find("ready") != std::string::npos; }, 20s))
      << sim.err();
  // It printed both devices, and the links point at them.
  for (const char* robot : {"left", "right"}) {
    const fs::path link = dir / "pty" / robot;
    ASSERT_TRUE(fs::is_symlink(link)) << link;
    const std::string line = std::string("pty ") + robot + " " + fs::read_symlink(link).string() +
                             " " + link.string() + "\n";
    EXPECT_NE(sim.out().find(line), std::string::npos) << sim.out();
    // And its scanner's, after the servos' lines and before "ready".
    const fs::path lidar = dir / "pty" / (std::string(robot) + "-lidar");
    ASSERT_TRUE(fs::is_symlink(lidar)) << lidar;
    const std::string lidar_line = std::string("lidar ") + robot + " " +
                                   fs::read_symlink(lidar).string() + " " + lidar.string() + "\n";
    const auto at = sim.out().find(lidar_line);
    EXPECT_NE(at, std::string::npos) << sim.out();
    EXPECT_GT(at, sim.out().find("pty right")) << sim.out();
    EXPECT_LT(at, sim.out().find("ready")) << sim.out();
  }
  sim.signal(SIGTERM);
  const auto code = sim.wait(10s);
  ASSERT_TRUE(code.has_value()) << "duo-sim did not stop on SIGTERM";
  EXPECT_EQ(*code, 0) << sim.err();
  EXPECT_FALSE(fs::exists(dir / "pty" / "left"));
  EXPECT_FALSE(fs::exists(dir / "pty" / "right"));
  EXPECT_FALSE(fs::is_symlink(dir / "pty" / "left-lidar"));
  EXPECT_FALSE(fs::is_symlink(dir / "pty" / "right-lidar"));
  EXPECT_NE(sim.out().find("summary {"), std::string::npos) << sim.out();
  fs::remove_all(dir);
}

// A 50 m x 50 m map image whose far part is a checkerboard of obstacle cells: half a million
// map boxes for the physics, a set-up of seconds. The task sits in the free 10 m corner.
fs::path checkerboard_scenario(const fs::path& dir) {
  constexpr int kSide = 1000;
  constexpr int kFree = 200;  // cells of the free corner, at the bottom left
  std::ofstream pgm(dir / "checkers.pgm", std::ios::binary);
  pgm << "P5\n" << kSide << " " << kSide << "\n255\n";
  for (int row = 0; row < kSide; ++row) {
    const int y = kSide - 1 - row;  // row 0 is the top of the picture
    for (int x = 0; x < kSide; ++x) {
      const bool free = (x < kFree && y < kFree) || (x + y) % 2 == 0;
      pgm.put(static_cast<char>(free ? 255 : 0));
    }
  }
  pgm.close();
  std::ofstream(dir / "checkers.yaml") << R"(name: checkers
map: {image: checkers.pgm, resolution: 0.05}
objects: [{position: [4.5, 2.5]}]
start: {left: [1.0, 3.0, 0.0], right: [1.0, 2.0, 0.0]}
goal: {left: [8.0, 3.0, 0.0], right: [8.0, 2.0, 0.0]}
net: {length: 1.45}
)";
  return dir / "checkers.yaml";
}

// Issue 13: SIGINT during the set-up (here: building half a million map boxes) ends the
// program at once; before, the handler only set a flag that no loop was polling yet.
TEST(DuoSimProgramTest, SigintDuringTheSetUpEndsItAtOnce) {
  test::DomainLease domain;
  const fs::path dir = scratch("setup");
  const fs::path scenario = checkerboard_scenario(dir);
  for (const int sig : {SIGINT, SIGTERM}) {
    test::Process sim({test::bin("duo-sim"), scenario.string(), "--domain",
                       std::to_string(domain.id()), "--pty-dir", (dir / "pty").string()});
    ASSERT_TRUE(test::wait_until(
        [&] { return sim.err().find("building the world") != std::string::npos; }, 60s))
        << sim.err();
    sim.signal(sig);
    const auto code = sim.wait(20s);
    ASSERT_TRUE(code.has_value()) << "duo-sim did not answer signal " << sig << " in its set-up";
    EXPECT_EQ(sim.out().find("ready"), std::string::npos)
        << "the signal came after the set-up: the test proves nothing\n"
        << sim.out();
    EXPECT_EQ(*code, 128 + sig) << sim.err();
  }
  fs::remove_all(dir);
}

TEST(DuoSimProgramTest, WritesTheTraceAtFiftyHertzOfSimulatedTime) {
  const fs::path dir = scratch("trace");
  const auto r =
      test::run({test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45", "--duration", "1.0",
                 "--speed", "max", "--trace", (dir / "trace.jsonl").string()},
                30s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "trace.jsonl");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The header, the state at t = 0, then one line per 20 ms.
  EXPECT_EQ(count_lines(text), 1 + 1 + 50);
  EXPECT_NE(text.find("\"format\":\"tetherduo-sim-trace/1\""), std::string::npos);
  EXPECT_NE(text.find("\"t\":1.0"), std::string::npos);
  fs::remove_all(dir);
}

TEST(DuoSimProgramTest, PublishesGroundTruthPosesAndObjects) {
  test::DomainLease domain;
  services::Node node("sim_test", "/duo", domain.id());
  std::mutex mutex;
  std::vector<double> stamps;
  auto left = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "/duo/left/pose", services::QosProfile::sensor(),
      [&](const geometry_msgs::msg::PoseStamped& m) {
        std::lock_guard lock(mutex);
        stamps.push_back(services::to_seconds(m.header().stamp()));
      });
  auto right = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "/duo/right/pose", services::QosProfile::sensor());
  auto objects = node.create_subscription<duo_msgs::msg::ObjectStates>(
      "/duo/sim/objects", services::QosProfile::sensor());

  test::Process sim({test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45", "--domain",
                     std::to_string(domain.id())});
  ASSERT_TRUE(test::wait_until(
      [&] {
        std::lock_guard lock(mutex);
        return stamps.size() >= 50 && right->latest() && objects->latest();
      },
      30s))
      << "left poses " << stamps.size() << ", right pose " << right->latest().has_value()
      << ", objects " << objects->latest().has_value() << "; publishers matched: left "
      << left->publisher_count() << " right " << right->publisher_count() << " objects "
      << objects->publisher_count() << "\nduo-sim stdout:\n"
      << sim.out() << "\nstderr:\n"
      << sim.err();
  const auto l = *left->latest();
  const auto r = *right->latest();
  EXPECT_EQ(l.header().frame_id(), "map");
  EXPECT_NEAR(l.pose().position().x(), 0.6, 1e-3);  // lab-8's start, nothing moves it
  EXPECT_NEAR(l.pose().position().y(), 2.05, 1e-3);
  EXPECT_NEAR(r.pose().position().y(), 1.45, 1e-3);
  EXPECT_NEAR(l.pose().orientation().w(), 1.0, 1e-6);
  const auto o = *objects->latest();
  ASSERT_EQ(o.objects().size(), 8u);
  EXPECT_EQ(o.objects()[3].id(), 3u);
  EXPECT_NEAR(o.objects()[3].x(), 2.5, 1e-6);
  EXPECT_NEAR(o.objects()[3].y(), 2.6, 1e-6);
  EXPECT_FALSE(o.objects()[3].in_net());
  {
    // Stamps are on the simulated clock: multiples of the 10 ms pose period apart.
    std::lock_guard lock(mutex);
    for (std::size_t i = 1; i < stamps.size(); ++i) {
      const double periods = (stamps[i] - stamps[i - 1]) / 0.01;
      EXPECT_NEAR(periods, std::round(periods), 1e-3) << i;
      EXPECT_GE(std::round(periods), 1.0) << i;
    }
  }
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s), std::optional<int>(0));
}

TEST(DuoSimProgramTest, NoPoseLeavesTheRobotsPoseToALocaliser) {
  // The truth is on /duo/sim/<robot>/pose; /duo/<robot>/pose has no publisher at all.
  test::DomainLease domain;
  services::Node node("sim_test", "/duo", domain.id());
  auto truth = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "/duo/sim/left/pose", services::QosProfile::sensor());
  auto pose = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "/duo/left/pose", services::QosProfile::sensor());
  test::Process sim({test::bin("duo-sim"), kLab8.string(), "--net-length", "1.45", "--no-pose",
                     "--domain", std::to_string(domain.id())});
  auto objects = node.create_subscription<duo_msgs::msg::ObjectStates>(
      "/duo/sim/objects", services::QosProfile::sensor());
  ASSERT_TRUE(
      test::wait_until([&] { return truth->latest().has_value() && objects->latest(); }, 30s))
      << sim.err();
  EXPECT_NEAR(truth->latest()->pose().position().x(), 0.6, 1e-3);  // lab-8's start
  // The simulator is up (its truth and objects heard): /duo/left/pose has no publisher.
  EXPECT_EQ(pose->publisher_count(), 0u);
  EXPECT_FALSE(pose->latest().has_value());
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s), std::optional<int>(0));
}

}  // namespace
}  // namespace duo::sim
