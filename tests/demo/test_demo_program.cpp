// `duo demo` as a real process: the whole job on open-3 (planner, simulator, two bridges, two
// controllers) and on lab-8, both controllers compared on open-3, a refused scenario, and an
// interrupt mid-mission.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace duo::cli::demo {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const fs::path kSource = DUO_SOURCE_DIR;

fs::path temp_dir(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("duo-demo-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Our stack's programs still running on `domain` (every child the demo starts gets --domain).
std::vector<std::string> leftovers(int domain) {
  const std::set<std::string> ours = {"duo-sim", "duo-bridge", "duo-controller", "duo-planner"};
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::ifstream in(entry.path() / "cmdline");
    std::stringstream ss;
    ss << in.rdbuf();
    std::vector<std::string> args;
    std::string arg;
    while (std::getline(ss, arg, '\0')) args.push_back(arg);
    if (args.empty() || !ours.count(fs::path(args[0]).filename().string())) continue;
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "--domain" && args[i + 1] == std::to_string(domain)) {
        found.push_back(entry.path().filename().string() + " " + args[0]);
      }
    }
  }
  return found;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The stop of docs/demo.md: /duo/stop, both bridges at zero torque, then the processes one by
// one, so each bridge released its wheels over a pty that still answered, the trace (the
// simulator's own record, written to its end) ends with the wheels at zero, and no pty link
// is left pointing nowhere.
void expect_stopped_in_order(const fs::path& out, const std::string& demo_err) {
  EXPECT_NE(demo_err.find("both bridges report zero torque written"), std::string::npos)
      << demo_err;
  for (const char* robot : {"left", "right"}) {
    const std::string log = slurp(out / "logs" / (std::string("bridge-") + robot + ".log"));
    EXPECT_EQ(log.find("could not release the wheels"), std::string::npos) << robot << ":\n" << log;
    EXPECT_NE(log.find("wheels released"), std::string::npos) << robot << ":\n" << log;
  }
  std::ifstream trace(out / "trace.jsonl");
  std::string line, last;
  while (std::getline(trace, line)) {
    if (!line.empty()) last = line;
  }
  const auto j = nlohmann::json::parse(last);
  for (const char* robot : {"left", "right"}) {
    EXPECT_EQ(j[robot]["wheel_torque"], nlohmann::json::array({0.0, 0.0})) << robot << ": " << last;
  }
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_FALSE(entry.is_symlink() && !fs::exists(entry.path()))
        << entry.path() << " is a dangling link";
  }
}

// `duo demo scenarios/<scenario>.yaml --out out --domain domain [extra...]`, to its end.
test::RunResult run_demo(const std::string& scenario, const fs::path& out, int domain,
                         const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {test::bin("duo"),
                                   "demo",
                                   (kSource / "scenarios" / (scenario + ".yaml")).string(),
                                   "--out",
                                   out.string(),
                                   "--domain",
                                   std::to_string(domain)};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run(args, 140s);
}

TEST(DemoProgramTest, OpenThreeRunsToSuccessAndWritesReportPlotsAndLogs) {
  test::DomainLease domain;
  const fs::path out = temp_dir("open3");
  const auto r = run_demo("open-3", out, domain.id());
  ASSERT_TRUE(fs::exists(out / "report.json")) << r.err;
  const auto j = read_json(out / "report.json");
  EXPECT_EQ(r.exit_code, 0) << j.dump(2) << "\n" << r.err;
  EXPECT_EQ(j["scenario"], "open-3");
  EXPECT_EQ(j["controller"], "mrac");
  EXPECT_EQ(j["success"], true) << j.dump(2);
  EXPECT_GT(j["net_length"].get<double>(), 0.3);
  EXPECT_GT(j["duration_s"].get<double>(), 10.0);
  EXPECT_EQ(j["objects"]["total"], 3);
  EXPECT_EQ(j["objects"]["delivered"], 3);
  EXPECT_EQ(j["collisions"]["robot_robot"], 0);
  EXPECT_EQ(j["collisions"]["robot_obstacle"], 0);
  for (const char* robot : {"left", "right"}) {
    const auto& t = j["tracking"][robot];
    EXPECT_GT(t["rms_m"].get<double>(), 0.0) << robot;  // a real trace is never exact
    EXPECT_LE(t["rms_m"].get<double>(), t["max_m"].get<double>()) << robot;
    // Below the agents' own stop bound (0.20 m): a run above it would have stopped.
    EXPECT_LT(t["max_m"].get<double>(), 0.20) << robot;
  }
  EXPECT_EQ(j["plan"]["status"], "ok");
  EXPECT_GE(j["plan"]["N"].get<int>(), 5);
  EXPECT_GT(j["plan"]["planning_s"].get<double>(), 0.0);
  std::set<std::string> names;
  for (const auto& p : j["processes"]) {
    names.insert(p["name"].get<std::string>());
    EXPECT_EQ(p["exit"], 0) << p["name"];  // each shut down cleanly on SIGTERM
    EXPECT_GT(p["max_rss_mb"].get<double>(), 1.0) << p["name"];
    EXPECT_TRUE(fs::file_size(out / "logs" / (p["name"].get<std::string>() + ".log")) > 0)
        << p["name"];
  }
  const std::set<std::string> expected = {"planner",         "sim",
                                          "bridge-left",     "bridge-right",
                                          "controller-left", "controller-right",
                                          "localizer-left",  "localizer-right"};
  EXPECT_EQ(names, expected);
  // The poses were the localisers' (--pose lidar, the default), against the simulator's truth:
  // the bars, RMS 2 cm, max 5 cm, heading RMS 1 degree.
  for (const char* robot : {"left", "right"}) {
    const auto& l = j["localisation"][robot];
    EXPECT_LT(l["rms_m"].get<double>(), 0.02) << robot;
    EXPECT_LT(l["max_m"].get<double>(), 0.05) << robot;
    EXPECT_LT(l["heading_rms_rad"].get<double>(), 0.01745) << robot;
    const std::string log = slurp(out / "logs" / (std::string("localizer-") + robot + ".log"));
    EXPECT_NE(log.find("tracking: localised at"), std::string::npos) << log;
    EXPECT_EQ(log.find("lost:"), std::string::npos) << log;
    EXPECT_NE(log.find("stopped: "), std::string::npos) << log;  // its scanner's motor off
  }
  for (const char* f : {"plan.json", "plan.png", "plan.svg", "executed.png", "executed.svg",
                        "wheel_torques.png", "wheel_torques.svg", "tracking_error.svg",
                        "mrac_payload.png", "mrac_drag.svg", "trace.jsonl"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_NE(r.out.find("report: " + (out / "report.json").string()), std::string::npos) << r.out;
  EXPECT_TRUE(leftovers(domain.id()).empty());
  expect_stopped_in_order(out, r.err);
  fs::remove_all(out);
}

// lab-8, the default and the main job, end to end (issue 20's bars: every object, no contact
// with an obstacle, tracking RMS at most 3 cm and max at most 8 cm; measured 4 mm and 2 cm).
// Delivered by cli.md's rule (within the net length of the goals' midpoint): lab-8's net
// holds 7 of the 8 at the goal, objects[3] counts from where it lies (docs/planner.md,
// "Gathering as the net does it").
TEST(DemoProgramTest, LabEightDeliversAllEightObjectsWithinTheTrackingBars) {
  test::DomainLease domain;
  const fs::path out = temp_dir("lab8");
  const auto r = run_demo("lab-8", out, domain.id());
  ASSERT_TRUE(fs::exists(out / "report.json")) << r.err;
  const auto j = read_json(out / "report.json");
  EXPECT_EQ(r.exit_code, 0) << j.dump(2) << "\n" << r.err;
  EXPECT_EQ(j["success"], true) << j.dump(2);
  EXPECT_EQ(j["objects"]["delivered"], 8) << j.dump(2);
  EXPECT_EQ(j["collisions"]["robot_obstacle"], 0) << j.dump(2);
  EXPECT_EQ(j["collisions"]["robot_robot"], 0) << j.dump(2);
  for (const char* robot : {"left", "right"}) {
    EXPECT_LE(j["tracking"][robot]["rms_m"].get<double>(), 0.03) << robot << j.dump(2);
    EXPECT_LE(j["tracking"][robot]["max_m"].get<double>(), 0.08) << robot << j.dump(2);
  }
  // Driven slower than planned where the wheels could not keep the plan's clock.
  EXPECT_GT(j["pacing"]["paced_s"].get<double>(), j["pacing"]["planned_s"].get<double>());
  EXPECT_GT(j["pacing"]["slowed_steps"].get<int>(), 0);
  EXPECT_TRUE(leftovers(domain.id()).empty());
  if (!::testing::Test::HasFailure()) fs::remove_all(out);  // else its logs say why
}

// --compare: one plan, a run with each controller on a fresh stack in its own directory, then
// the summary, its table and the overlay. MRAC delivers everything; the model-based law (Eq. 18,
// feedforward only) stops on its tracking bound on the way, so the exit code is 1.
TEST(DemoProgramTest, CompareRunsOnePlanWithEachControllerAndSummarisesThem) {
  test::DomainLease domain;
  const fs::path out = temp_dir("compare");
  const auto r = run_demo("open-3", out, domain.id(), {"--compare", "--pose", "truth"});
  ASSERT_TRUE(fs::exists(out / "summary.json")) << r.err;
  const auto j = read_json(out / "summary.json");
  ASSERT_EQ(j["runs"].size(), 2u) << j.dump(2);
  EXPECT_EQ(j["runs"][0]["controller"], "mrac");
  EXPECT_EQ(j["runs"][1]["controller"], "model");
  bool all = true;
  for (const auto& run : j["runs"]) {
    const fs::path dir = out / run["dir"].get<std::string>();
    ASSERT_TRUE(fs::exists(dir / "report.json")) << dir;
    const auto report = read_json(dir / "report.json");
    EXPECT_EQ(report["controller"], run["controller"]);
    EXPECT_EQ(report["success"], run["success"]);
    EXPECT_EQ(report["processes"].size(), 5u) << report.dump(2);  // its own stack, no planner
    for (const char* f : {"trace.jsonl", "executed.png", "logs/sim.log", "logs/bridge-left.log"})
      EXPECT_TRUE(fs::exists(dir / f)) << dir / f;
    all = all && run["success"].get<bool>();
  }
  EXPECT_EQ(j["runs"][0]["success"], true) << j.dump(2);
  EXPECT_EQ(j["controllers"][0]["succeeded"], 1) << j.dump(2);
  EXPECT_EQ(j["controllers"][1]["controller"], "model");
  EXPECT_EQ(r.exit_code, all ? 0 : 1) << r.err;
  EXPECT_TRUE(fs::exists(out / "plan.json"));
  EXPECT_TRUE(fs::exists(out / "logs" / "planner.log"));  // one planner for both runs
  EXPECT_TRUE(fs::exists(out / "overlay.png"));
  EXPECT_TRUE(fs::exists(out / "overlay.svg"));
  EXPECT_NE(r.out.find("time to failure"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("summary: " + (out / "summary.json").string()), std::string::npos) << r.out;
  EXPECT_TRUE(leftovers(domain.id()).empty());
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

TEST(DemoProgramTest, BadScenarioExits2WithTheReadersLineAndStartsNothing) {
  const fs::path out = temp_dir("bad");
  const auto r = test::run(
      {test::bin("duo"), "demo", std::string(DUO_SHARED_DIR) + "/scenarios/bad/misspelt-key.yaml",
       "--out", out.string()},
      30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("misspelt-key.yaml: robot.radious: unknown key"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  const auto speed =
      test::run({test::bin("duo"), "demo", "--speed", "10", "--out", out.string()}, 30s);
  EXPECT_EQ(speed.exit_code, 2);
  EXPECT_NE(speed.err.find("--speed: only 1 (real time)"), std::string::npos) << speed.err;
  const auto runs =
      test::run({test::bin("duo"), "demo", "--runs", "0", "--out", out.string()}, 30s);
  EXPECT_EQ(runs.exit_code, 2);
  EXPECT_NE(runs.err.find("--runs: expected 1 to 20, got 0"), std::string::npos) << runs.err;
  EXPECT_FALSE(fs::exists(out));
}

// Issue 13: `duo demo DIR` said "not found" where `duo plan DIR` says "is a directory": now
// both give the scenario reader's line, and exit 2, starting nothing.
TEST(DemoProgramTest, AScenarioPathIsRefusedInTheWordsOfDuoPlan) {
  const fs::path out = temp_dir("paths");
  const fs::path dir = fs::temp_directory_path();
  for (const std::string& given : {dir.string(), std::string("/nonexistent/x.yaml")}) {
    const auto demo = test::run({test::bin("duo"), "demo", given, "--out", out.string()}, 30s);
    const auto plan = test::run({test::bin("duo"), "plan", given}, 30s);
    EXPECT_EQ(demo.exit_code, 2) << demo.err;
    EXPECT_EQ(demo.err, plan.err);
    EXPECT_EQ(plan.exit_code, 2) << plan.err;
  }
  const auto relative =
      test::run({test::bin("duo"), "demo", "no-such-dir/x.yaml", "--out", out.string()}, 30s);
  EXPECT_EQ(relative.exit_code, 2);
  EXPECT_EQ(relative.err.rfind("error: no-such-dir/x.yaml: no such file", 0), 0u) << relative.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(DemoProgramTest, SigintMidMissionStopsEveryChildAndStillReports) {
  test::DomainLease domain;
  const fs::path out = temp_dir("sigint");
  services::Node node("demo_test", "/duo", domain.id());
  auto mission = node.create_subscription<duo_msgs::msg::MissionState>(
      "/duo/mission", services::QosProfile::latched(1));
  test::Process demo({test::bin("duo"), "demo", (kSource / "scenarios/open-3.yaml").string(),
                      "--out", out.string(), "--domain", std::to_string(domain.id())});
  const auto executing = [&] {
    const auto m = mission->latest();
    return m && m->state() == "executing" && m->elapsed() > 2.0;
  };
  ASSERT_TRUE(test::wait_until(executing, 90s)) << demo.err();
  demo.signal(SIGINT);
  const auto code = demo.wait(40s);
  ASSERT_TRUE(code.has_value()) << "the demo did not end after SIGINT";
  EXPECT_EQ(*code, 1) << demo.err();
  EXPECT_TRUE(leftovers(domain.id()).empty());
  ASSERT_TRUE(fs::exists(out / "report.json"));
  const auto j = read_json(out / "report.json");
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["processes"].size(), 8u);
  EXPECT_NE(j["failures"].dump().find("interrupted"), std::string::npos) << j.dump(2);
  expect_stopped_in_order(out, demo.err());
  EXPECT_TRUE(test::wait_until(
      [&] { return mission->latest() && mission->latest()->state() == "aborted"; }, 5s));
  fs::remove_all(out);
}

}  // namespace
}  // namespace duo::cli::demo
