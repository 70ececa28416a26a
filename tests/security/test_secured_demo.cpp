// The whole duo under DDS Security (docs/security.md): `duo demo --security KEYSTORE` on open-3
// runs every program under its role's identity (mission client -> controllers -> bridges,
// localisers -> controllers) to a successful mission, while intruders publish forged poses and
// wheel torques on its domain all along: without a certificate (a pose, a torque), with
// another lab's (a pose), with our monitor's certificate and permissions it signed itself (a
// torque). The mission is unharmed, and the robots' programs log each refusal naming the
// intruder. A run that stops safely on Fast DDS 2.9.1's stalled handshake between two of our
// own programs, or whose left bridge never finished the handshake with the forger (so never
// saw its permissions to refuse them), is tried again (at most three runs).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "scratch.hpp"
#include "test_keystores.hpp"

namespace {

namespace fs = std::filesystem;
namespace test = duo::test;
using duo::test::Process;
using duo::test::test_keystores;
using json = nlohmann::json;
using namespace std::chrono_literals;

TEST(SecuredDemoTest, OpenThreeSucceedsUnderSecurityWhileIntrudersPublishForgedPosesAndTorques) {
  duo::test::DomainLease domain;
  const std::string dom = std::to_string(domain.id());
  const fs::path out =
      fs::temp_directory_path() / ("duo-secured-demo-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto& keys = test_keystores();

  // 1 m off the robots' true poses: a controller that took one would stop on its tracking error.
  const auto intruder = [&](const std::string& topic, const std::string& type,
                            const std::string& yaml, const std::string& rate,
                            const std::string& security, const std::string& identity) {
    std::vector<std::string> argv = {
        duo::test::bin("duo"), "topic", "pub", topic, type, yaml, "--rate", rate, "--domain", dom,
        "--security",          security};
    if (!identity.empty()) argv.insert(argv.end(), {"--identity", identity});
    return std::make_unique<Process>(argv);
  };
  const std::string forged_pose = "{header: auto, pose: {position: {x: 1.0, y: 1.0}}}";
  std::vector<std::unique_ptr<Process>> intruders;
  intruders.push_back(
      intruder("/duo/left/pose", "geometry_msgs/msg/PoseStamped", forged_pose, "50", "off", ""));
  intruders.push_back(intruder("/duo/left/pose", "geometry_msgs/msg/PoseStamped", forged_pose, "50",
                               keys.theirs.string(), "localiser-left"));
  // The forger's grant is controller-left's: it may create its wheel_torque writer.
  intruders.push_back(intruder("/duo/left/wheel_torque", "duo_msgs/msg/WheelTorque",
                               "{stamp: now, left: -1.0, right: 1.0}", "100", keys.forged.string(),
                               "monitor"));
  intruders.push_back(intruder("/duo/right/wheel_torque", "duo_msgs/msg/WheelTorque",
                               "{stamp: now, left: 1.0, right: -1.0}", "100", "off", ""));

  // Fast DDS 2.9.1 sometimes never completes the handshake of two of our own participants
  // (docs/security.md, "Known limitation"): the mission then stops safely before it moves, and
  // both sides say which peer has not authenticated. Such a run is tried again, at most
  // twice; any other failure fails the test.
  const auto stalled_with = [](const std::string& log, std::initializer_list<const char*> peers) {
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("has not authenticated") == std::string::npos) continue;
      for (const char* peer : peers) {
        if (line.find(peer) != std::string::npos) return true;
      }
    }
    return false;
  };
  const auto stalled = [&](const fs::path& logs) {
    for (const auto& entry : fs::directory_iterator(logs)) {
      if (stalled_with(duo::test::read_file(entry.path()),
                       {"(\"/duo/left/", "(\"/duo/right/", "(\"/duo/sim\")", "(\"/duo/planner\")",
                        "(\"/duo/demo"})) {
        return true;
      }
    }
    return false;
  };
  // The forger's refusal needs a completed handshake: the same stall can keep it from the left
  // bridge while the mission succeeds.
  const std::string forger_refused =
      "its permissions are not signed by this keystore's permissions CA";
  const auto forger_stalled = [&](const fs::path& logs) {
    const std::string log = duo::test::read_file(logs / "bridge-left.log");
    return log.find(forger_refused) == std::string::npos &&
           stalled_with(log, {"(\"/duo/_duo_topic_pub_raw\")"});
  };
  fs::path run;
  json j;
  test::RunResult r;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    run = out / ("attempt-" + std::to_string(attempt));
    r = duo::test::run(
        {duo::test::bin("duo"), "demo", std::string(DUO_SOURCE_DIR) + "/scenarios/open-3.yaml",
         "--out", run.string(), "--domain", dom, "--security", keys.ours.string()},
        130s);
    ASSERT_TRUE(fs::exists(run / "report.json")) << r.err;
    j = json::parse(duo::test::read_file(run / "report.json"));
    if (j["success"] == true && !forger_stalled(run / "logs")) break;
    if (j["success"] == true) {
      ::testing::Test::RecordProperty("forger_stalled_attempt_" + std::to_string(attempt), "yes");
      continue;
    }
    ASSERT_TRUE(stalled(run / "logs")) << "failed, and not on a stalled handshake:\n"
                                       << j.dump(2) << "\n"
                                       << r.err;
    EXPECT_TRUE(j["collisions"].is_null() || j["collisions"]["robot_obstacle"] == 0) << j.dump(2);
    ::testing::Test::RecordProperty("stalled_attempt_" + std::to_string(attempt), "yes");
  }
  for (auto& p : intruders) {
    EXPECT_TRUE(p->running()) << p->err();  // it was there all along
    p->signal(SIGINT);
    p->wait(10s);
  }
  EXPECT_EQ(r.exit_code, 0) << j.dump(2) << "\n" << r.err;
  EXPECT_EQ(j["success"], true) << j.dump(2);
  EXPECT_EQ(j["objects"]["delivered"], 3) << j.dump(2);
  for (const char* robot : {"left", "right"}) {
    EXPECT_LT(j["tracking"][robot]["max_m"].get<double>(), 0.20) << robot;
  }
  for (const auto& p : j["processes"]) {
    const std::string name = p["name"].get<std::string>();
    const std::string log = duo::test::read_file(run / "logs" / (name + ".log"));
    EXPECT_THAT(log, ::testing::HasSubstr("DDS Security on: identity")) << name;
  }
  const std::string left = duo::test::read_file(run / "logs" / "controller-left.log");
  EXPECT_THAT(left, ::testing::HasSubstr("authenticate")) << left;
  EXPECT_THAT(left, ::testing::HasSubstr("(\"/duo/_duo_topic_pub_raw\")")) << left;
  const std::string bridge_left = duo::test::read_file(run / "logs" / "bridge-left.log");
  EXPECT_THAT(bridge_left, ::testing::HasSubstr(forger_refused)) << bridge_left;
  const std::string bridge_right = duo::test::read_file(run / "logs" / "bridge-right.log");
  EXPECT_THAT(bridge_right, ::testing::HasSubstr("it did not authenticate")) << bridge_right;
  EXPECT_THAT(bridge_right, ::testing::HasSubstr("(\"/duo/_duo_topic_pub_raw\")")) << bridge_right;
  if (!::testing::Test::HasFailure()) fs::remove_all(out);  // else its logs say why
}

}  // namespace
