#pragma once
// A gathering task, as ../shared/spec/scenario.md defines it, once read and validated.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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
const char* to_string(ExpansionCost e);  // "u_shape" | "none" | "fixed"
std::optional<ExpansionCost> expansion_from_string(const std::string& s);

//! Weights of the paper's Eqs. 4-10 (defaults: Sec. IV-A).
struct Weights {
  double t1{300}, t2{10};
  double K1{1e7}, K2{1e7}, K3{1e7};
  double kd1{20}, kd2{15};
  double b1{110}, b2{110}, b3{1};
  double a1{1}, a2{1}, a3{1}, a4{1};
};

struct PlannerOptions {
  std::optional<int> N;         // points per trajectory; nullopt = "auto"
  double safety_margin{0.21};   // gamma; defaults to robot.radius
  double step_length_max{0.05}; // Delta L_max [m]
  double step_turn_max{0.1};    // Delta phi_max [rad]
  double step_time{0.2};        // [s]
  int iterations{8};            // N_total of Algorithm 1
  ExpansionCost expansion{ExpansionCost::kUShape};
  Weights weights;
};

struct NetSpec {
  std::optional<double> length;  // d_max [m]; nullopt = "auto"
  double search_min{0.6};        // with auto: the range the estimate may choose from [m]
  double search_max{4.0};
};

struct Scenario {
  std::string name;
  std::filesystem::path source;  // the file it was read from (empty when built in memory)
  OccupancyGrid grid;            // image and/or size, with the boxes painted on
  std::vector<Box> obstacles;    // the boxes as written (the grid already holds them)
  std::vector<ObjectSpec> objects;
  std::vector<Circle> circles;   // merged, as scenario.md says
  Pose2 start_left, start_right, goal_left, goal_right;
  double robot_radius{0.21};
  NetSpec net;
  PlannerOptions planner;
};

//! A refused scenario: what() is the one line of scenario.md,
//! "error: <file>: <key path>: <what is wrong>".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, const std::string& key_path, const std::string& what);
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }

 private:
  std::string file_;
  std::string key_path_;
};

//! Reads and validates a scenario file (images are resolved relative to it).
//! Throws ScenarioError naming the file, the key path and the fault.
Scenario load_scenario(const std::filesystem::path& file);
//! The same from YAML text; `display_name` names it in errors, `base_dir` resolves images.
Scenario parse_scenario(const std::string& yaml_text, const std::string& display_name,
                        const std::filesystem::path& base_dir = {});

//! Runs every rule of scenario.md on a scenario built in memory (the planning service builds
//! one from a request): paints `obstacles` onto the grid (harmless if already painted), wraps
//! the headings and computes `circles` from `objects`. Throws ScenarioError.
void validate_and_finish(Scenario& scenario, const std::string& display_name);

//! The circles of scenario.md: bounding circle size/sqrt(2) plus margin, merged until none
//! overlap.
std::vector<Circle> merge_object_circles(const std::vector<ObjectSpec>& objects, double margin);

}  // namespace duo::core
