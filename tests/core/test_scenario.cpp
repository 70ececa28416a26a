// The scenario reader: every rule of scenario.md, the shared good and bad files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "duo/core/scenario.hpp"

namespace duo::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path kShared = DUO_SHARED_DIR;
const fs::path kOwn = fs::path(DUO_SOURCE_DIR) / "scenarios";

// A valid scenario; tests replace one line to break one rule.
const std::string kBase = R"(name: base
map:
  resolution: 0.05
  size: [5.0, 3.0]
  obstacles:
    - {center: [2.5, 2.7], size: [0.4, 0.2]}
objects:
  - {position: [1.6, 1.5]}
  - {position: [2.5, 1.7], size: 0.08, mass: 0.03}
start:
  left:  [0.6, 1.8, 0.0]
  right: [0.6, 1.2, 0.0]
goal:
  left:  [4.4, 1.8, 0.0]
  right: [4.4, 1.2, 0.0]
robot: {radius: 0.21}
net: {length: 1.45}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The message of the refusal, or "" when the text was accepted.
std::string refusal(const std::string& text, const fs::path& base_dir = {}) {
  try {
    parse_scenario(text, "t.yaml", base_dir);
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    EXPECT_EQ(what.rfind("error: t.yaml: ", 0), 0u) << what;
    return what;
  }
  return "";
}

TEST(ScenarioReader, AcceptsTheBaseScenario) {
  const Scenario s = parse_scenario(kBase, "t.yaml");
  EXPECT_EQ(s.name, "base");
  EXPECT_EQ(s.grid.width(), 100);
  EXPECT_EQ(s.grid.height(), 60);
  EXPECT_TRUE(s.grid.occupied_at(Vec2(2.5, 2.7)));
  EXPECT_FALSE(s.grid.occupied_at(Vec2(2.0, 2.7)));
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(s.objects[1].size, 0.08);
  EXPECT_EQ(s.objects[1].mass, 0.03);
  EXPECT_FALSE(s.objects[0].mass.has_value());
  EXPECT_EQ(s.start_right, (Pose2{0.6, 1.2, 0.0}));
  EXPECT_EQ(s.net.length, 1.45);
  EXPECT_DOUBLE_EQ(s.planner.safety_margin, 0.21) << "gamma defaults to robot.radius";
  EXPECT_EQ(s.circles.size(), 2u);
}

TEST(ScenarioReader, ReadsEveryPlannerOverride) {
  const Scenario s = parse_scenario(kBase + R"(planner:
  N: 150
  safety_margin: 0.25
  step_length_max: 0.04
  step_turn_max: 0.2
  step_time: 0.1
  iterations: 3
  expansion_cost: fixed
  weights: {t1: 1, t2: 2, K1: 3, K2: 4, K3: 5, kd1: 6, kd2: 7, b1: 8, b2: 9, b3: 10, a1: 11,
            a2: 12, a3: 13, a4: 14}
)",
                                    "t.yaml");
  EXPECT_EQ(s.planner.N, 150);
  EXPECT_DOUBLE_EQ(s.planner.safety_margin, 0.25);
  EXPECT_DOUBLE_EQ(s.planner.step_length_max, 0.04);
  EXPECT_DOUBLE_EQ(s.planner.step_turn_max, 0.2);
  EXPECT_DOUBLE_EQ(s.planner.step_time, 0.1);
  EXPECT_EQ(s.planner.iterations, 3);
  EXPECT_EQ(s.planner.expansion, ExpansionCost::kFixed);
  EXPECT_DOUBLE_EQ(s.planner.weights.t1, 1);
  EXPECT_DOUBLE_EQ(s.planner.weights.K3, 5);
  EXPECT_DOUBLE_EQ(s.planner.weights.a4, 14);
}

TEST(ScenarioReader, DefaultsNetToAutoOverTheDefaultRange) {
  const Scenario s = parse_scenario(replace(kBase, "net: {length: 1.45}\n", ""), "t.yaml");
  EXPECT_FALSE(s.net.length.has_value());
  EXPECT_DOUBLE_EQ(s.net.search_min, 0.6);
  EXPECT_DOUBLE_EQ(s.net.search_max, 4.0);
  const Scenario a =
      parse_scenario(replace(kBase, "net: {length: 1.45}",
                             "net: {length: auto, search: [0.9, 2.5]}\nplanner: {N: auto}"),
                     "t.yaml");
  EXPECT_FALSE(a.net.length.has_value());
  EXPECT_FALSE(a.planner.N.has_value());
  EXPECT_DOUBLE_EQ(a.net.search_min, 0.9);
  EXPECT_DOUBLE_EQ(a.net.search_max, 2.5);
}

TEST(ScenarioReader, DefaultsTheRadiusToTheRobotDescription) {
  const Scenario s = parse_scenario(replace(kBase, "robot: {radius: 0.21}\n", ""), "t.yaml");
  EXPECT_EQ(s.robot_radius, duo::RobotDescription{}.radius);
  EXPECT_EQ(s.planner.safety_margin, s.robot_radius) << "gamma defaults to robot.radius";
}

TEST(ScenarioReader, HangsTheNetWhereTheRobotDescriptionSaysItsBackEdgeIs) {
  EXPECT_EQ(parse_scenario(kBase, "t.yaml").net_anchor_back,
            duo::RobotDescription{}.footprint_back);
  duo::RobotDescription longer;
  longer.footprint_back = -0.3;
  EXPECT_EQ(parse_scenario(kBase, "t.yaml", {}, longer).net_anchor_back, -0.3);
}

TEST(ScenarioReader, KeepsTheDefaultSearchAboveALargeRobot) {
  // 2 r = 0.8 m > 0.6 m: the range starts at 2 r + 0.05 and ends at least twice that.
  const Scenario s =
      parse_scenario(replace(replace(kBase, "robot: {radius: 0.21}", "robot: {radius: 0.4}"),
                             "net: {length: 1.45}", "planner: {safety_margin: 0.21}"),
                     "t.yaml");
  EXPECT_DOUBLE_EQ(s.net.search_min, 0.85);
  EXPECT_DOUBLE_EQ(s.net.search_max, 4.0);
}

TEST(ScenarioReader, WrapsHeadings) {
  const Scenario s =
      parse_scenario(replace(kBase, "left:  [4.4, 1.8, 0.0]", "left:  [4.4, 1.8, 6.5]"), "t.yaml");
  EXPECT_NEAR(s.goal_left.phi, 6.5 - 2 * M_PI, 1e-12);
}

struct Broken {
  const char* from;
  const char* to;
  const char* expect;  // a substring of the refusal
};

class ScenarioRule : public ::testing::TestWithParam<Broken> {};

TEST_P(ScenarioRule, IsEnforced) {
  const Broken b = GetParam();
  EXPECT_THAT(refusal(replace(kBase, b.from, b.to)), HasSubstr(b.expect));
}

INSTANTIATE_TEST_SUITE_P(
    EveryRule, ScenarioRule,
    ::testing::Values(
        Broken{"name: base", "name: my lab", "name: must be letters"},
        Broken{"name: base\n", "", "t.yaml: name: is required"},
        Broken{"robot: {radius: 0.21}", "robot: {radius: 0.21, colour: red}",
               "robot.colour: unknown key"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplan: {}",
               "t.yaml: plan: unknown key (did you mean 'planner'?)"},
        Broken{"robot: {radius: 0.21}", "robot: {radius: 0.21, radius: 0.3}",
               "robot.radius: duplicate key"},
        Broken{"{position: [1.6, 1.5]}", "{position: [1.0]}",
               "objects[0].position: expected [x, y], got [1.0]"},
        Broken{"{position: [1.6, 1.5]}", "{position: [1.6, abc]}", "objects[0].position: expected"},
        Broken{"{position: [1.6, 1.5]}", "{position: [1.6, .inf]}",
               "objects[0].position: must be finite"},
        Broken{"size: 0.08", "size: -0.08", "objects[1].size: must be positive"},
        Broken{"mass: 0.03", "mass: 0", "objects[1].mass: must be positive"},
        Broken{"{position: [1.6, 1.5]}", "{position: [5.6, 1.5]}",
               "objects[0].position: (5.6, 1.5) lies outside the map"},
        Broken{"objects:\n  - {position: [1.6, 1.5]}\n  - {position: [2.5, 1.7], size: 0.08, mass: "
               "0.03}",
               "objects: []", "objects: needs at least one object"},
        Broken{"resolution: 0.05", "resolution: 0", "map.resolution: must be positive"},
        Broken{"size: [5.0, 3.0]", "size: [5.02, 3.0]",
               "map.size: must be a whole number of cells"},
        Broken{"size: [5.0, 3.0]", "size: [5.0, -3.0]", "map.size: must be positive"},
        Broken{"size: [5.0, 3.0]", "origin: [0, 0, 0]", "map: needs an image or a size"},
        Broken{"size: [5.0, 3.0]", "size: [5.0, 3.0]\n  origin: [0, 0, 0.3]",
               "map.origin: yaw must be 0"},
        Broken{"size: [5.0, 3.0]", "size: [5.0, 3.0]\n  negate: 1",
               "map.negate: only applies with map.image"},
        Broken{"size: [0.4, 0.2]}", "size: [0.4, 0]}", "map.obstacles[0].size: must be positive"},
        Broken{"right: [0.6, 1.2, 0.0]", "right: [0.6, 1.2]",
               "start.right: expected [x, y, heading], got [0.6, 1.2]"},
        Broken{"right: [4.4, 1.2, 0.0]", "right: [4.4, -0.2, 0.0]",
               "goal.right: (4.4, -0.2) lies outside the map"},
        Broken{"left:  [0.6, 1.8, 0.0]", "left:  [0.6, 2.85, 0.0]",
               "start.left: (0.6, 2.85) lies 0.15 m from the edge of the map, closer than "
               "planner.safety_margin (0.21 m)"},
        Broken{"left:  [4.4, 1.8, 0.0]", "left:  [2.5, 2.4, 0.0]",
               "goal.left: (2.5, 2.4) lies 0.2 m from the obstacle map.obstacles[0]"},
        Broken{"left:  [4.4, 1.8, 0.0]", "left:  [2.5, 2.7, 0.0]",
               "goal.left: (2.5, 2.7) lies inside the obstacle map.obstacles[0]"},
        Broken{"robot: {radius: 0.21}", "robot: {radius: -1}",
               "robot.radius: must be > 0 m, got -1"},
        Broken{"net: {length: 1.45}", "net: {length: 0.42}",
               "net.length: must exceed 2 * robot.radius = 0.42 m, got 0.42 m"},
        Broken{"net: {length: 1.45}", "net: {length: auto, search: [0.3, 2.0]}",
               "net.search: must exceed 2 * robot.radius"},
        Broken{"net: {length: 1.45}", "net: {length: auto, search: [2.0, 1.0]}",
               "net.search: must be increasing"},
        Broken{"net: {length: 1.45}", "net: {length: auto, search: [0.45, 0.48]}",
               "net.search: the net (0.48 m) cannot span the circle of objects[0]"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {N: 1}",
               "planner.N: must be in [2, 10000], got 1"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {N: 2.5}",
               "planner.N: expected a whole number"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {step_time: 0}",
               "planner.step_time: must be in (0, 10] s, got 0"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {iterations: 0}",
               "planner.iterations: must be in [1, 1000], got 0"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {expansion_cost: wide}",
               "planner.expansion_cost: must be one of u_shape, none, fixed, got wide"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {weights: {K4: 1}}",
               "planner.weights.K4: unknown key"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {weights: {K1: -1}}",
               "planner.weights.K1: must be >= 0, got -1"},
        Broken{"net: {length: 1.45}", "net: {length: 1.45}\nplanner: {safety_margin: .nan}",
               "planner.safety_margin: must be a finite number"},
        Broken{"{position: [1.6, 1.5]}", "{position: [2.5, 2.4]}",
               "objects[0]: its circle (centre (2.5, 2.4), radius 0.2454 m with the safety "
               "margin) touches the obstacle map.obstacles[0]"},
        Broken{"robot: {radius: 0.21}", "robot: 3", "robot: expected a mapping of keys, got 3"}));

TEST(ScenarioReader, ChecksTheNetAgainstMergedCircles) {
  // Objects 0.5 m apart: their circles (0.245 m and 0.267 m) merge into one 1.01 m across.
  const std::string merged = replace(kBase, "{position: [1.6, 1.5]}", "{position: [2.5, 2.2]}");
  EXPECT_EQ(refusal(merged), "");
  EXPECT_THAT(refusal(replace(merged, "length: 1.45", "length: 0.9")),
              HasSubstr("t.yaml: net.length: the net (0.9 m) cannot span the circle of objects[0] "
                        "and objects[1] (1.012 m across)"));
}

TEST(ScenarioReader, RefusesWhatIsNotYaml) {
  EXPECT_THAT(refusal("name: [unclosed\nmap: {"), HasSubstr("t.yaml: not valid YAML"));
  EXPECT_THAT(refusal(""), HasSubstr("t.yaml: the file is empty"));
  EXPECT_THAT(refusal("- a list"), HasSubstr("expected a mapping"));
}

TEST(ScenarioReader, MeasuresClearanceFromTheSafetyMarginNotTheRadius) {
  // 0.23 m from the edge: fine with gamma = 0.21, refused with gamma = 0.25.
  const std::string near_edge = replace(kBase, "left:  [0.6, 1.8, 0.0]", "left:  [0.6, 2.77, 0.0]");
  EXPECT_EQ(refusal(near_edge), "");
  EXPECT_THAT(refusal(near_edge + "planner: {safety_margin: 0.25}\n"),
              HasSubstr("start.left: (0.6, 2.77) lies 0.23 m from the edge of the map"));
}

// --- the shared scenarios -------------------------------------------------------------------

TEST(SharedScenarios, AreAllAccepted) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kShared / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scenario(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 5);
}

TEST(SharedScenarios, Lab8ReadsAsWritten) {
  const Scenario s = load_scenario(kShared / "scenarios/lab-8.yaml");
  EXPECT_EQ(s.name, "lab-8");
  EXPECT_EQ(s.grid.width(), 100);
  EXPECT_EQ(s.grid.height(), 70);
  EXPECT_EQ(s.objects.size(), 8u);
  EXPECT_EQ(s.circles.size(), 8u);
  EXPECT_EQ(s.obstacles.size(), 2u);
  EXPECT_FALSE(s.net.length.has_value());
  EXPECT_DOUBLE_EQ(s.net.search_min, 0.6);
  EXPECT_DOUBLE_EQ(s.net.search_max, 3.0);
  EXPECT_EQ(s.planner.N, 200);
  // The 0.5 x 0.7 box at (2.2, 0.35) covers exactly 10 x 14 cells.
  int cells = 0;
  for (auto c : s.grid.cells()) cells += c;
  EXPECT_EQ(cells, 10 * 14 + 12 * 12);  // and 0.6 x 0.6 at (3.0, 3.2): 12 x 12
}

TEST(SharedScenarios, MappedFiveReadsTheImage) {
  const Scenario s = load_scenario(kShared / "scenarios/mapped-5.yaml");
  EXPECT_EQ(s.grid.width(), 90);
  EXPECT_EQ(s.grid.height(), 64);
  EXPECT_TRUE(s.grid.occupied(0, 0)) << "the walls of room.pgm";
  EXPECT_FALSE(s.grid.occupied_at(Vec2(s.start_left.x, s.start_left.y)));
}

// duo-localizer --map: a map_server map file gives the same grid as the scenario's section.
TEST(MapFile, ReadsAMapServerFileAsTheScenarioReadsItsMap) {
  const fs::path dir = fs::temp_directory_path() / ("duo-map-file-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const auto write = [&dir](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const std::string image = (kShared / "scenarios/maps/room.pgm").string();
  const fs::path good = write("room.yaml", "image: " + image +
                                               "\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"
                                               "negate: 0\noccupied_thresh: 0.65\n"
                                               "free_thresh: 0.196\nmode: trinary\n");
  const OccupancyGrid grid = load_map_file(good);
  EXPECT_EQ(grid.cells(), load_scenario(kShared / "scenarios/mapped-5.yaml").grid.cells());

  const fs::path scaled =
      write("scale.yaml", "image: " + image + "\nresolution: 0.05\nmode: scale\n");
  EXPECT_THAT([&] { load_map_file(scaled); },
              ::testing::ThrowsMessage<ScenarioError>(HasSubstr("trinary")));
  const fs::path typo = write("typo.yaml", "image: " + image + "\nresolutoin: 0.05\n");
  EXPECT_THAT([&] { load_map_file(typo); },
              ::testing::ThrowsMessage<ScenarioError>(HasSubstr("resolutoin")));
  fs::remove_all(dir);
}

struct BadFile {
  const char* file;
  const char* key_path;
  const char* fault;
};

class SharedBadScenario : public ::testing::TestWithParam<BadFile> {};

TEST_P(SharedBadScenario, IsRefusedNamingItsFault) {
  const BadFile b = GetParam();
  const fs::path file = kShared / "scenarios/bad" / b.file;
  try {
    load_scenario(file);
    FAIL() << file << " was accepted";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.key_path(), b.key_path) << what;
    EXPECT_THAT(what, HasSubstr(b.fault));
    EXPECT_EQ(what.rfind("error: " + file.string() + ": ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryBadFile, SharedBadScenario,
    ::testing::Values(
        BadFile{"goal-outside.yaml", "goal.left", "(5.4, 1.8) lies outside the map"},
        BadFile{"missing-goal.yaml", "goal", "is required"},
        BadFile{"missing-image.yaml", "map.image", "nowhere.pgm': no such file"},
        BadFile{"misspelt-key.yaml", "robot.radious", "unknown key (did you mean 'radius'?)"},
        BadFile{"nan-object.yaml", "objects[1].position", "must be finite numbers"},
        BadFile{"negative-resolution.yaml", "map.resolution", "must be positive, got -0.05"},
        BadFile{"net-too-short.yaml", "net.length", "cannot span the circle of objects[0]"},
        BadFile{"not-yaml.yaml", "", "not valid YAML"},
        BadFile{"object-by-obstacle.yaml", "objects[1]", "touches the obstacle map.obstacles[0]"},
        BadFile{"start-in-obstacle.yaml", "start.right",
                "lies inside the obstacle map.obstacles[0]"}),
    [](const auto& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      for (auto& c : name) c = c == '-' ? '_' : c;
      return name;
    });

TEST(SharedBadScenario, CoversEveryFileInTheFolder) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kShared / "scenarios/bad")) {
    EXPECT_THROW(load_scenario(entry.path()), ScenarioError) << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 10);
}

// The bounds of scenario.hpp (kMax...), which scenario.md leaves to us (docs/configuration.md):
// each file is a typo a person makes, refused before anything sized by it is built.
const fs::path kOwnBad = fs::path(DUO_SOURCE_DIR) / "tests/core/scenarios/bad";

class OwnBadScenario : public ::testing::TestWithParam<BadFile> {};

TEST_P(OwnBadScenario, IsRefusedByItsBound) {
  const BadFile b = GetParam();
  const fs::path file = kOwnBad / b.file;
  try {
    load_scenario(file);
    FAIL() << file << " was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key_path(), b.key_path) << e.what();
    EXPECT_EQ(std::string(e.what()),
              "error: " + file.string() + ": " + b.key_path + ": " + b.fault);
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryBound, OwnBadScenario,
    ::testing::Values(
        BadFile{"net-in-millimetres.yaml", "net.length",
                "must be at most the map's diagonal (5.831 m), got 1450 m"},
        BadFile{"search-past-the-map.yaml", "net.search",
                "must be at most the map's diagonal (5.831 m), got [0.6, 1000] m"},
        BadFile{"too-many-points.yaml", "planner.N", "must be in [2, 10000], got 1e+06"},
        BadFile{"too-many-iterations.yaml", "planner.iterations",
                "must be in [1, 1000], got 1e+05"},
        BadFile{"step-time-in-millis.yaml", "planner.step_time", "must be in (0, 10] s, got 200"},
        BadFile{"resolution-in-millimetres.yaml", "map.resolution",
                "must be at most 1 m per cell, got 50 m"},
        BadFile{"map-too-wide.yaml", "map", "must be at most 1000 m a side, got 2000 x 3 m"},
        BadFile{"too-many-objects.yaml", "objects", "has 1001 objects, more than 1000"},
        BadFile{"mass-in-grams.yaml", "objects[1].mass", "must be at most 100 kg, got 3e+04 kg"}),
    [](const auto& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      for (auto& c : name) c = c == '-' ? '_' : c;
      return name;
    });

TEST(OwnBadScenario, CoversEveryFileInTheFolder) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kOwnBad)) {
    EXPECT_THROW(load_scenario(entry.path()), ScenarioError) << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 9);
}

TEST(ScenarioBounds, TheDefaultSearchRangeEndsWithinASmallMap) {
  // A 2 m x 1.5 m map (diagonal 2.5 m): the default range [0.6, 4] would reach past it.
  const std::string small = replace(
      replace(replace(replace(replace(kBase, "size: [5.0, 3.0]", "size: [2.0, 1.5]"),
                              "  obstacles:\n    - {center: [2.5, 2.7], size: [0.4, 0.2]}\n", ""),
                      "  - {position: [2.5, 1.7], size: 0.08, mass: 0.03}\n", ""),
              "net: {length: 1.45}", "net: {length: auto}"),
      "  left:  [4.4, 1.8, 0.0]\n  right: [4.4, 1.2, 0.0]",
      "  left:  [1.7, 1.0, 0.0]\n  right: [1.7, 0.5, 0.0]");
  const std::string placed =
      replace(replace(replace(small, "left:  [0.6, 1.8, 0.0]", "left:  [0.3, 1.0, 0.0]"),
                      "right: [0.6, 1.2, 0.0]", "right: [0.3, 0.5, 0.0]"),
              "{position: [1.6, 1.5]}", "{position: [1.0, 0.75]}");
  const Scenario s = parse_scenario(placed, "t.yaml");
  EXPECT_DOUBLE_EQ(s.net.search_max, 2.5);
  EXPECT_DOUBLE_EQ(s.net.search_min, 0.6);
}

TEST(OwnScenarios, ShipTheSharedOnesAndTheirMap) {
  for (const char* name :
       {"lab-8.yaml", "open-3.yaml", "corridor-6.yaml", "paper-sim.yaml", "mapped-5.yaml"}) {
    EXPECT_NO_THROW(load_scenario(kOwn / name)) << name;
  }
  EXPECT_TRUE(fs::exists(kOwn / "maps/room.pgm"));
}

TEST(ScenarioReader, NamesAMissingFile) {
  try {
    load_scenario("/nonexistent/lab.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "error: /nonexistent/lab.yaml: no such file");
  }
}

TEST(ValidateAndFinish, RunsTheRulesOnAScenarioBuiltInMemory) {
  Scenario s = parse_scenario(kBase, "t.yaml");
  s.circles.clear();
  validate_and_finish(s, "request");
  EXPECT_EQ(s.circles.size(), 2u);
  s.objects[0].position.x() = std::nan("");
  try {
    validate_and_finish(s, "request");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key_path(), "objects[0].position");
    EXPECT_THAT(e.what(), HasSubstr("error: request: objects[0].position: must be finite"));
  }
  Scenario empty;
  EXPECT_THROW(validate_and_finish(empty, "request"), ScenarioError);
}

TEST(ValidateAndFinish, AppliesTheOptionsFieldListsToAScenarioBuiltInMemory) {
  const auto refused = [](Scenario s) -> std::string {
    try {
      validate_and_finish(s, "request");
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  Scenario s = parse_scenario(kBase, "t.yaml");
  s.planner.N = 1;
  EXPECT_EQ(refused(s), "error: request: planner.N: must be in [2, 10000], got 1");
  s = parse_scenario(kBase, "t.yaml");
  s.planner.weights.b2 = -3;
  EXPECT_EQ(refused(s), "error: request: planner.weights.b2: must be >= 0, got -3");
  s = parse_scenario(kBase, "t.yaml");
  s.net.search_min = 5.0;
  EXPECT_EQ(refused(s), "error: request: net.search: must be increasing, got [5, 4]");
  s = parse_scenario(kBase, "t.yaml");
  s.robot_radius = std::nan("");
  EXPECT_THAT(refused(s), HasSubstr("error: request: robot.radius: must be a finite number"));
}

TEST(ValidateAndFinish, PaintsTheBoxesOfAScenarioBuiltInMemory) {
  Scenario s = parse_scenario(kBase, "t.yaml");
  s.grid = OccupancyGrid(100, 60, 0.05);  // as a request would carry it: boxes not painted
  s.obstacles.push_back({Vec2(1.0, 0.5), Vec2(0.2, 0.2)});
  validate_and_finish(s, "request");
  EXPECT_TRUE(s.grid.occupied_at(Vec2(2.5, 2.7)));
  EXPECT_TRUE(s.grid.occupied_at(Vec2(1.0, 0.5)));
  EXPECT_FALSE(s.grid.occupied_at(Vec2(1.0, 1.0)));
}

}  // namespace
}  // namespace duo::core

namespace duo::core {
namespace {

// Scenarios over a map image written into a temporary folder.
class ImageScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("duo_core_image_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // 40 x 30 px at 0.1 m = 4 x 3 m: white, with a black 4 x 4 px block whose top-left pixel is
    // (20, 5), i.e. cells x 20..23, rows 30-1-5-3 = 21..24 from the bottom: [2.0, 2.4] x
    // [2.1, 2.5].
    std::string pgm = "P5\n# test\n40 30\n255\n";
    for (int y = 0; y < 30; ++y) {
      for (int x = 0; x < 40; ++x) pgm += (x >= 20 && x < 24 && y >= 5 && y < 9) ? '\0' : '\xff';
    }
    std::ofstream(dir_ / "room.pgm", std::ios::binary) << pgm;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string yaml(const std::string& map_extra) const {
    return "name: img\nmap:\n  image: room.pgm\n  resolution: 0.1\n" + map_extra +
           "objects: [{position: [1.0, 1.5]}]\n"
           "start: {left: [0.5, 1.8, 0], right: [0.5, 1.2, 0]}\n"
           "goal: {left: [3.5, 1.8, 0], right: [3.5, 1.2, 0]}\nnet: {length: 1.0}\n";
  }
  std::string refusal_of(const std::string& text) const {
    try {
      parse_scenario(text, "t.yaml", dir_);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(ImageScenario, ReadsThePgmTheRightWayUp) {
  const Scenario s = parse_scenario(yaml(""), "t.yaml", dir_);
  EXPECT_EQ(s.grid.width(), 40);
  EXPECT_EQ(s.grid.height(), 30);
  EXPECT_TRUE(s.grid.occupied_at(Vec2(2.2, 2.3)));
  EXPECT_FALSE(s.grid.occupied_at(Vec2(2.2, 0.7))) << "not flipped";
  EXPECT_FALSE(s.grid.occupied_at(Vec2(1.95, 2.3)));
}

TEST_F(ImageScenario, NegateSwapsFreeAndOccupied) {
  // Negated, the white room is all obstacle: the start is inside one.
  EXPECT_THAT(refusal_of(yaml("  negate: 1\n")), HasSubstr("start.left: (0.5, 1.8) lies inside"));
}

TEST_F(ImageScenario, ChecksTheSizeAgainstTheImage) {
  EXPECT_EQ(refusal_of(yaml("  size: [4.0, 3.0]\n")), "");
  EXPECT_THAT(refusal_of(yaml("  size: [5.0, 3.0]\n")),
              HasSubstr("map.size: [5, 3] does not match the image '" +
                        (dir_ / "room.pgm").string() + "' (40 x 30 pixels = 4 x 3 m at 0.1 m)"));
}

TEST_F(ImageScenario, RefusesInconsistentThresholdsAndAMissingResolution) {
  EXPECT_THAT(refusal_of(yaml("  free_thresh: 0.7\n")),
              HasSubstr("map.free_thresh: must be below map.occupied_thresh"));
  EXPECT_THAT(refusal_of(yaml("  occupied_thresh: 1.5\n")),
              HasSubstr("map.occupied_thresh: must be between 0 and 1"));
  std::string no_res = yaml("");
  no_res.erase(no_res.find("  resolution: 0.1\n"), 18);
  EXPECT_THAT(refusal_of(no_res), HasSubstr("map.resolution: is required with map.image"));
}

TEST_F(ImageScenario, RefusesAnUnreadableImageNamingIt) {
  std::ofstream(dir_ / "room.pgm", std::ios::binary) << "P5\n40 30\n255\nshort";
  EXPECT_THAT(refusal_of(yaml("")), HasSubstr("map.image: image '" + (dir_ / "room.pgm").string() +
                                              "': PGM pixel data is truncated"));
}

}  // namespace
}  // namespace duo::core
