#pragma once
// A gathering task, as ../shared/spec/scenario.md defines it, once read and validated.

#include <array>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "duo/common/config/fields.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/core/geometry.hpp"
#include "duo/core/grid.hpp"

namespace duo::core {

//! An axis-aligned obstacle box painted onto the grid.
struct Box {
  Vec2 center{Vec2::Zero()};
  Vec2 size{Vec2::Zero()};  // width, height [m]
};

//! One object to gather: a cube of side `size` [m].
struct ObjectSpec {
  Vec2 position{Vec2::Zero()};
  double size{0.05};
  std::optional<double> mass;  // [kg]; an extension for the simulator (default 0.025)
};

//! A merged object circle of the paper (O_j = [x, y, r]): bounding circles plus margin.
struct Circle {
  Vec2 center{Vec2::Zero()};
  double radius{0.0};
  std::vector<int> objects;  // indices into Scenario::objects it encloses
};

enum class ExpansionCost { kUShape, kNone, kFixed };
//! The one list of the expansion costs' names (scenario.md's planner.expansion_cost).
constexpr auto enum_table(ExpansionCost) {
  return std::array{std::pair{ExpansionCost::kUShape, "u_shape"},  // the paper's Eq. 8
                    std::pair{ExpansionCost::kNone, "none"},       // Baseline 1
                    std::pair{ExpansionCost::kFixed, "fixed"}};    // Baseline 2
}
static_assert(enum_table_complete(enum_table(ExpansionCost{}), ExpansionCost::kFixed));
inline const char* to_string(ExpansionCost e) { return config::enum_name(e); }

//! The largest task any reader accepts, file or request (docs/configuration.md, "Bounds"):
//! past these a value is a typo, not a task, and accepting it would only exhaust the machine.
inline constexpr int kMaxObjects = 1000;
inline constexpr int kMaxObstacles = 10000;
inline constexpr int kMaxPoints = 10000;       // N per trajectory the planner can hold
inline constexpr int kMaxIterations = 1000;    // N_total of Algorithm 1
inline constexpr double kMaxMapSide = 1000;    // [m], either side of the map
inline constexpr double kMaxResolution = 1;    // [m] per cell
inline constexpr double kMaxStepTime = 10;     // [s] between two points
inline constexpr double kMaxObjectMass = 100;  // [kg]: a cube two small robots can still push

// The field lists below are the rules of scenario.md for the options a scenario file and a
// planning request share: the scenario reader reads them (config::read_into) and the request
// codec and validate_and_finish check them (config::validate), so each range is stated once.

//! Weights of the paper's Eqs. 4-10 (defaults: Sec. IV-A).
struct Weights {
  double t1{300}, t2{10};
  double K1{1e7}, K2{1e7}, K3{1e7};
  double kd1{20}, kd2{15};
  double b1{110}, b2{110}, b3{1};
  double a1{1}, a2{1}, a3{1}, a4{1};

  template <typename Archive>
  void describe(Archive& a) {
    // A negative weight would reward what it should penalise.
    const auto w = config::Rule::non_negative();
    a.field("t1", t1, "", w, "distance travelled, Eq. 4");
    a.field("t2", t2, "", w, "distance travelled, Eq. 4");
    a.field("K1", K1, "", w, "inside the inflated map, Eq. 5");
    a.field("K2", K2, "", w, "inside an object circle, Eq. 6");
    a.field("K3", K3, "", w, "net length outside its band, Eq. 8");
    a.field("kd1", kd1, "", w, "net expansion, Eq. 8");
    a.field("kd2", kd2, "", w, "net expansion, Eq. 8");
    a.field("b1", b1, "", w, "smoothness (accelerations), Eq. 9");
    a.field("b2", b2, "", w, "smoothness (accelerations), Eq. 9");
    a.field("b3", b3, "", w, "smoothness (accelerations), Eq. 9");
    a.field("a1", a1, "", w, "Eq. 10: the smoothness term");
    a.field("a2", a2, "", w, "Eq. 10: the distance term");
    a.field("a3", a3, "", w, "Eq. 10: the obstacle terms");
    a.field("a4", a4, "", w, "Eq. 10: the expansion term");
  }
};

struct PlannerOptions {
  std::optional<int> N;                             // points per trajectory; nullopt = "auto"
  double safety_margin{RobotDescription{}.radius};  // gamma; a scenario defaults it to its radius
  double step_length_max{0.05};                     // Delta L_max [m]
  double step_turn_max{0.1};                        // Delta phi_max [rad]
  double step_time{0.2};                            // [s]
  int iterations{8};                                // N_total of Algorithm 1
  ExpansionCost expansion{ExpansionCost::kUShape};
  Weights weights;

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("N", N, "", Rule::in(2, kMaxPoints), "points per robot trajectory; auto sizes it");
    a.field("safety_margin", safety_margin, "m", Rule::positive(), "gamma");
    a.field("step_length_max", step_length_max, "m", Rule::positive(), "Delta L_max per step");
    a.field("step_turn_max", step_turn_max, "rad", Rule::above_up_to(0, std::numbers::pi),
            "Delta phi_max per step");
    a.field("step_time", step_time, "s", Rule::above_up_to(0, kMaxStepTime),
            "between consecutive points");
    a.field("iterations", iterations, "", Rule::in(1, kMaxIterations), "N_total of Algorithm 1");
    a.field("expansion_cost", expansion, "", {}, "u_shape (Eq. 8), none or fixed (Baselines)");
    a.section("weights", weights, "the paper's Eqs. 4-10");
  }
};

struct NetSpec {
  std::optional<double> length;  // d_max [m]; nullopt = "auto"
  double search_min{0.6};        // with auto: the range the estimate may choose from [m]
  double search_max{4.0};

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("length", length, "m", Rule::positive(), "d_max, or auto: the planner estimates it");
    // The file writes the range as one list [shortest, longest]; the struct keeps its ends.
    std::array<double, 2> search{search_min, search_max};
    a.field("search", search, "m", Rule::positive(), "with auto: the lengths it may choose from");
    search_min = search[0];
    search_max = search[1];
    a.check(search_min < search_max, "search",
            "must be increasing, got [" + config::format_number(search_min) + ", " +
                config::format_number(search_max) + "]");
  }
};

//! The `robot:` section of a scenario: only the robot's size matters to a task.
struct RobotSpec {
  double radius{RobotDescription{}.radius};  // the one default: the robot description's

  template <typename Archive>
  void describe(Archive& a) {
    a.field("radius", radius, "m", config::Rule::positive(), "circumscribed radius of one robot");
  }
};

struct Scenario {
  std::string name;
  std::filesystem::path source;  // the file it was read from (empty when built in memory)
  OccupancyGrid grid;            // image and/or size, with the boxes painted on
  std::vector<Box> obstacles;    // the boxes as written (the grid already holds them)
  std::vector<ObjectSpec> objects;
  std::vector<Circle> circles;  // merged, as scenario.md says
  Pose2 start_left, start_right, goal_left, goal_right;
  double robot_radius{RobotSpec{}.radius};
  NetSpec net;
  PlannerOptions planner;
  // Where the net hangs from each robot, along its heading from the pose point [m]: not a
  // key of the file but the robot description's footprint_back (the middle of the back
  // edge, as the simulator ties it), like robot.radius when the file has none.
  double net_anchor_back{RobotDescription{}.footprint_back};
};

//! A refused scenario: what() is the one line of scenario.md,
//! "error: <file>: <key path>: <what is wrong>" -- the refusal of every reader, so one catch
//! serves a scenario and a config file alike.
using ScenarioError = config::ConfigError;

//! Reads and validates a scenario file (images are resolved relative to it). A file without
//! robot.radius takes `described.radius`, the robot description's (docs/robot.md).
//! Throws ScenarioError naming the file, the key path and the fault.
Scenario load_scenario(const std::filesystem::path& file, const RobotDescription& described = {});
//! The same from YAML text; `display_name` names it in errors, `base_dir` resolves images.
Scenario parse_scenario(const std::string& yaml_text, const std::string& display_name,
                        const std::filesystem::path& base_dir = {},
                        const RobotDescription& described = {});

//! Reads a map_server map file (MAP.yaml: image, resolution, origin, negate, occupied_thresh,
//! free_thresh, mode trinary) into a grid, with the thresholds of a scenario's map section.
//! Throws ScenarioError naming the file and the key.
OccupancyGrid load_map_file(const std::filesystem::path& file);

//! Runs every rule of scenario.md on a scenario built in memory (the planning service builds
//! one from a request): paints `obstacles` onto the grid (harmless if already painted), wraps
//! the headings and computes `circles` from `objects`. Throws ScenarioError.
void validate_and_finish(Scenario& scenario, const std::string& display_name);

//! The circles of scenario.md: bounding circle size/sqrt(2) plus margin, merged until none
//! overlap.
std::vector<Circle> merge_object_circles(const std::vector<ObjectSpec>& objects, double margin);

}  // namespace duo::core
