// A world's setup from a scenario, the net length to simulate, the simulation's options, and
// the trace file read back.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "duo/core/scenario.hpp"
#include "duo/sim/scenario_setup.hpp"
#include "duo/sim/simulation.hpp"
#include "duo/sim/trace.hpp"

namespace duo::sim {
namespace {

namespace fs = std::filesystem;

core::Scenario scenario_with_masses() {
  return core::parse_scenario(R"(name: masses
map: {resolution: 0.05, size: [6.0, 4.0]}
objects:
  - {position: [3.0, 2.0]}
  - {position: [4.0, 2.5], size: 0.08, mass: 0.05}
start: {left: [1.0, 2.3, 0.0], right: [1.0, 1.7, 0.0]}
goal: {left: [5.0, 2.3, 0.0], right: [5.0, 1.7, 0.0]}
robot: {radius: 0.21}
net: {length: auto, search: [0.6, 2.0]}
)",
                              "masses.yaml");
}

TEST(ScenarioSetupTest, ObjectsKeepTheirSizeAndMassOrTheDefaults) {
  const core::Scenario s = scenario_with_masses();
  const WorldSetup setup = setup_from_scenario(s, 1.2, ObjectParams{});
  ASSERT_EQ(setup.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(setup.objects[0].size, 0.05);
  EXPECT_DOUBLE_EQ(setup.objects[0].mass, 0.025);
  EXPECT_DOUBLE_EQ(setup.objects[1].size, 0.08);
  EXPECT_DOUBLE_EQ(setup.objects[1].mass, 0.05);
  EXPECT_EQ(setup.start[index(Side::kLeft)], s.start_left);
  EXPECT_EQ(setup.start[index(Side::kRight)], s.start_right);
  EXPECT_DOUBLE_EQ(setup.net_length, 1.2);
}

TEST(ScenarioSetupTest, TheNetLengthComesFromTheFlagElseTheScenario) {
  core::Scenario s = scenario_with_masses();
  EXPECT_THROW(choose_net_length(s, std::nullopt), std::invalid_argument);  // auto
  EXPECT_DOUBLE_EQ(choose_net_length(s, 1.45), 1.45);
  s.net.length = 2.0;
  EXPECT_DOUBLE_EQ(choose_net_length(s, std::nullopt), 2.0);
  EXPECT_DOUBLE_EQ(choose_net_length(s, 1.0), 1.0);  // the plan's length wins
  EXPECT_THROW(choose_net_length(s, -1.0), std::invalid_argument);
}

TEST(SimulationOptionsTest, ValidateNamesTheBadField) {
  const SimParams physics;
  SimulationOptions o;
  EXPECT_NO_THROW(o.validate(physics));
  o.rates.pose = 2000.0;  // faster than a 1 kHz step
  EXPECT_THROW(o.validate(physics), config::ConfigError);
  o = SimulationOptions{};
  o.duration = 0.0;
  EXPECT_THROW(o.validate(physics), std::invalid_argument);
  o = SimulationOptions{};
  o.rates.objects = -1.0;
  try {
    o.validate(physics);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "error: simulation options: rates.objects: must be > 0 Hz, got -1");
  }
}

TEST(TraceTest, HeaderAndSamplesReadBackWithEveryBody) {
  const core::Scenario s = scenario_with_masses();
  const fs::path file =
      fs::temp_directory_path() / ("duo-sim-trace-" + std::to_string(::getpid()) + ".jsonl");
  {
    SimulationOptions options;
    options.servos = false;
    options.speed = std::nullopt;
    options.duration = 0.1;
    options.trace = file;
    Simulation sim(s, 1.2, SimParams{}, options);
    sim.world().set_wheel_torques(Side::kLeft, 0.02, 0.02);
    sim.run([] { return true; }, {});
  }
  std::ifstream in(file);
  std::string line;
  std::vector<nlohmann::json> lines;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 1u + 1u + 5u);  // header, t = 0, five samples at 50 Hz
  const auto& header = lines[0];
  EXPECT_EQ(header["type"], "header");
  EXPECT_EQ(header["scenario"], "masses");
  EXPECT_EQ(header["net_links"], 12);
  EXPECT_EQ(header["objects"].size(), 2u);
  EXPECT_DOUBLE_EQ(header["objects"][1]["mass"].get<double>(), 0.05);
  EXPECT_EQ(header["static_boxes"].size(), 4u);  // an empty room: the border
  const auto& last = lines.back();
  EXPECT_NEAR(last["t"].get<double>(), 0.1, 1e-9);
  EXPECT_GT(last["left"]["x"].get<double>(), 1.0);  // it drove
  EXPECT_DOUBLE_EQ(last["right"]["x"].get<double>(), 1.0);
  EXPECT_EQ(last["left"]["wheel_torque"][0].get<double>(), 0.02);
  EXPECT_EQ(last["objects"].size(), 2u);
  EXPECT_EQ(last["objects"][0].size(), 4u);  // x, y, yaw, in_net
  EXPECT_EQ(last["net"].size(), 13u);        // anchors and joints
  EXPECT_EQ(last["contacts"]["robot_robot"], 0);
  for (std::size_t i = 2; i < lines.size(); ++i) {
    EXPECT_NEAR(lines[i]["t"].get<double>() - lines[i - 1]["t"].get<double>(), 0.02, 1e-9);
  }
  fs::remove(file);
}

TEST(TraceTest, AnUnwritableFileIsAClearError) {
  const core::Scenario s = scenario_with_masses();
  SimulationOptions options;
  options.servos = false;
  options.trace = "/nonexistent-dir/trace.jsonl";
  try {
    Simulation sim(s, 1.2, SimParams{}, options);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/trace.jsonl"), std::string::npos);
  }
}

}  // namespace
}  // namespace duo::sim
