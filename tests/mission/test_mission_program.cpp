// `duo mission` against the stack started as the Pis run it, each program its own process
// (duo-sim, two duo-bridge, two duo-controller; not through `duo demo`), from another process:
// a mission of an open-3 plan succeeds, a second one after `duo sim reset` too; `duo stop` in
// the middle of a mission stops both robots and `duo stop --release` lets the next one run;
// and each preflight refusal publishes nothing.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/duo_on_sim.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::mission {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kOpen3 = fs::path(DUO_SOURCE_DIR) / "scenarios" / "open-3.yaml";

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

struct DuoOptions {
  bool right_bridge{true};
  std::map<std::string, std::string> right_controller_env;  // e.g. a shifted clock
};

//! duo-sim on open-3, a bridge per robot on its pty and a controller per robot for the net of
//! open-3's plan, each its own process on a test domain, as the Pis' units start them.
class DuoOnSim : public test::DuoOnSim {
 public:
  explicit DuoOnSim(const std::string& name, const DuoOptions& options = DuoOptions())
      : test::DuoOnSim(name, stack_options(options)) {}

  //! A plan of open-3, planned once per test binary (the planner is deterministic).
  static fs::path plan() {
    static const fs::path file = [] {
      const fs::path f = fs::temp_directory_path() /
                         ("duo-mission-open-3-" + std::to_string(::getpid()) + ".plan.json");
      const auto r =
          test::run({test::bin("duo"), "plan", kOpen3.string(), "--out", f.string()}, 120s);
      EXPECT_EQ(r.exit_code, 0) << r.err;
      return f;
    }();
    return file;
  }
  static std::string net_length() {
    std::ostringstream s;
    s.precision(17);
    s << read_json(plan())["net_length"].get<double>();
    return s.str();
  }

 private:
  static test::DuoOnSimOptions stack_options(const DuoOptions& options) {
    test::DuoOnSimOptions o;
    o.scenario = kOpen3;
    o.right_bridge = options.right_bridge;
    o.controller_args = {"--net-length", net_length()};
    o.right_controller_env = options.right_controller_env;
    return o;
  }
};

// The preflight line of `check` in a run's stderr ("" when there is none).
std::string preflight_line(const std::string& err, const std::string& check) {
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    if (line.find("preflight " + check + " ") != std::string::npos) return line;
  }
  return "";
}

void expect_refused(const test::RunResult& r, const std::string& check, const std::string& words) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string line = preflight_line(r.err, check);
  EXPECT_NE(line.find("FAILED"), std::string::npos) << "no FAILED " << check << " in:\n" << r.err;
  EXPECT_NE(line.find(words), std::string::npos) << line;
  EXPECT_NE(r.err.find("nothing was published"), std::string::npos) << r.err;
}

void expect_success(const test::RunResult& r, const fs::path& out) {
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json j = read_json(out / "report.json");
  EXPECT_EQ(j["success"], true) << j.dump(2);
  EXPECT_EQ(j["objects"]["total"], 3) << j.dump(2);
  EXPECT_EQ(j["objects"]["delivered"], 3) << j.dump(2);
  EXPECT_TRUE(j["collisions"].is_null());
  for (const char* robot : {"left", "right"}) {
    EXPECT_GT(j["tracking"][robot]["rms_m"].get<double>(), 0.0) << robot;
    EXPECT_LT(j["tracking"][robot]["max_m"].get<double>(), 0.20) << robot;
  }
  for (const char* f : {"plan.png", "plan.svg", "driven.png", "driven.svg", "tracking_error.png",
                        "tracking_error.svg", "mission.mcap"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  for (const char* check :
       {"bridge-left", "bridge-right", "controller-left", "controller-right", "pose-left",
        "pose-right", "plan", "clock controller-left", "clock controller-right", "net"}) {
    EXPECT_NE(preflight_line(r.err, check).find(" ok "), std::string::npos) << check << " in:\n"
                                                                            << r.err;
  }
}

TEST(MissionProgramTest, RunsTwiceOnOneStackWithASimResetBetween) {
  DuoOnSim duo("duo-mission-twice");
  const auto first = duo.duo({"mission", "run", DuoOnSim::plan().string(), "--scenario",
                              kOpen3.string(), "--out", (duo.dir() / "m1").string()});
  expect_success(first, duo.dir() / "m1");

  // The robots are at their goals now: the same plan again is refused on their poses.
  expect_refused(duo.duo({"mission", "run", DuoOnSim::plan().string(), "--scenario",
                          kOpen3.string(), "--out", (duo.dir() / "refused").string()}),
                 "pose-left", "from the plan's start");

  const auto reset = duo.duo({"sim", "reset"}, 20s);
  ASSERT_EQ(reset.exit_code, 0) << reset.out << reset.err;
  // A second laptop watches the mission it did not start, to its end.
  test::Process second_run({test::bin("duo"), "mission", "run", DuoOnSim::plan().string(),
                            "--scenario", kOpen3.string(), "--out", (duo.dir() / "m2").string(),
                            "--domain", std::to_string(duo.domain())});
  const auto watch = duo.duo({"mission", "status", "--wait", "30"}, 120s);
  EXPECT_EQ(watch.exit_code, 0) << watch.out << watch.err;
  EXPECT_NE(watch.out.find("executing"), std::string::npos) << watch.out;
  EXPECT_NE(watch.out.find(": done"), std::string::npos) << watch.out;
  const auto second_exit = second_run.wait(120s);
  ASSERT_TRUE(second_exit.has_value());
  expect_success({*second_exit, second_run.out(), second_run.err()}, duo.dir() / "m2");
  // A new plan id each time, never 1.
  const auto id1 = read_json(duo.dir() / "m1" / "report.json")["plan_id"].get<unsigned>();
  const auto id2 = read_json(duo.dir() / "m2" / "report.json")["plan_id"].get<unsigned>();
  EXPECT_GT(id2, id1);
  EXPECT_GT(id1, 1u);
}

// The first trace line at or after wall time `at` [s]; its wheel torques.
std::vector<double> torques_at(const DuoOnSim& duo, double at) {
  std::ifstream in(duo.trace());
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("t") || !j.contains("left")) continue;  // a reset line
    if (duo.sim_ready_wall() + j["t"].get<double>() < at) continue;
    std::vector<double> out;
    for (const char* robot : {"left", "right"}) {
      for (const auto& v : j[robot]["wheel_torque"]) out.push_back(v.get<double>());
    }
    return out;
  }
  return {};
}

TEST(MissionProgramTest, StopInTheMiddleStopsBothAndReleaseLetsTheNextRun) {
  DuoOnSim duo("duo-mission-stop");
  test::Process mission({test::bin("duo"), "mission", "run", DuoOnSim::plan().string(),
                         "--scenario", kOpen3.string(), "--out", (duo.dir() / "m1").string(),
                         "--domain", std::to_string(duo.domain())});
  // Six seconds into the plan (its progress line): the robots are driving.
  ASSERT_TRUE(test::wait_until(
      [&] { return mission.err().find("mission:   6.") != std::string::npos; }, 60s))
      << mission.err();
  // The stop as the operator's `duo stop` writes it; its stamp is when it went out.
  services::Node node("mission_test", "/duo", duo.domain());
  auto stops = node.create_subscription<duo_msgs::msg::Stop>("/duo/stop",
                                                             services::QosProfile::reliable(10));
  const auto stop = duo.duo({"stop", "--why", "test stop"}, 10s);
  EXPECT_EQ(stop.exit_code, 0) << stop.out << stop.err;
  ASSERT_TRUE(test::wait_until([&] { return stops->latest().has_value(); }, 5s));
  const double stop_sent = services::to_seconds(stops->latest()->stamp());
  const auto ended = mission.wait(20s);
  ASSERT_TRUE(ended.has_value()) << mission.err();
  EXPECT_EQ(*ended, 1) << mission.err();
  const json report = read_json(duo.dir() / "m1" / "report.json");
  EXPECT_EQ(report["success"], false);
  EXPECT_NE(report["failures"][0].get<std::string>().find("test stop"), std::string::npos)
      << report.dump(2);
  // Within 100 ms of the stop's write every wheel's torque is zero in the simulator's own
  // record (its lines are 20 ms apart). A fresh `duo stop` process first needs its discovery,
  // a few hundred milliseconds (docs/performance.md), before it writes.
  ASSERT_TRUE(test::wait_until([&] { return !torques_at(duo, stop_sent + 0.2).empty(); }, 10s));
  for (const double t : torques_at(duo, stop_sent + 0.1)) EXPECT_EQ(t, 0.0);

  // Latched: a mission now is refused, naming the stop, until it is released.
  expect_refused(duo.duo({"mission", "run", DuoOnSim::plan().string(), "--scenario",
                          kOpen3.string(), "--out", (duo.dir() / "refused").string()}),
                 "bridge-left", "duo stop --release");
  const auto release = duo.duo({"stop", "--release"}, 10s);
  EXPECT_EQ(release.exit_code, 0) << release.out << release.err;
  ASSERT_EQ(duo.duo({"sim", "reset"}, 20s).exit_code, 0);
  expect_success(duo.duo({"mission", "run", DuoOnSim::plan().string(), "--scenario",
                          kOpen3.string(), "--out", (duo.dir() / "m2").string()}),
                 duo.dir() / "m2");
}

TEST(MissionProgramTest, RefusesWithoutABridge) {
  DuoOptions no_right_bridge;
  no_right_bridge.right_bridge = false;
  DuoOnSim duo("duo-mission-no-bridge", no_right_bridge);
  expect_refused(duo.duo({"mission", "run", DuoOnSim::plan().string(), "--scenario",
                          kOpen3.string(), "--out", (duo.dir() / "m").string()}),
                 "bridge-right", "no bridge_status heard");
}

TEST(MissionProgramTest, RefusesAnAgentWhoseClockIsOff) {
  DuoOptions shifted;
  shifted.right_controller_env = {{"DUO_TEST_CLOCK_SHIFT_MS", "50"}};
  DuoOnSim duo("duo-mission-clock", shifted);
  expect_refused(duo.duo({"mission", "run", DuoOnSim::plan().string(), "--scenario",
                          kOpen3.string(), "--out", (duo.dir() / "m").string()}),
                 "clock controller-right", "over 20 ms");
}

TEST(MissionProgramTest, RefusesAnInfeasiblePlan) {
  DuoOnSim duo("duo-mission-infeasible");
  json plan = read_json(DuoOnSim::plan());
  // The left robot's goal 2 m off: the plan no longer ends where the scenario says (check 1).
  auto& last = plan["left"].back();  // [t, x, y, phi]
  last[1] = last[1].get<double>() + 2.0;
  const fs::path bad = duo.dir() / "infeasible.plan.json";
  std::ofstream(bad) << plan.dump();
  expect_refused(duo.duo({"mission", "run", bad.string(), "--scenario", kOpen3.string(), "--out",
                          (duo.dir() / "m").string()}),
                 "plan", "infeasible");
}

TEST(MissionProgramTest, StatusWithNoMissionSaysSo) {
  test::DomainLease domain;
  const auto r = test::run({test::bin("duo"), "mission", "status", "--wait", "1", "--domain",
                            std::to_string(domain.id())},
                           20s);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("no mission on DDS domain"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace duo::mission
