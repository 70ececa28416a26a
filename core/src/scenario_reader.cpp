// Reading a scenario file (../shared/spec/scenario.md) into a Scenario. This file checks the
// shape and type of every value, and the ranges of the robot, net and planner options through
// their field lists (scenario.hpp); validate_and_finish (scenario_rules.cpp) then applies the
// rules that relate values to each other and to the map.
#include <fstream>
#include <sstream>

#include "duo/common/config/fields.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/map_image.hpp"
#include "duo/core/scenario.hpp"

namespace duo::core {
namespace {

using config::Field;
using config::Mapping;

constexpr std::size_t kMaxFileBytes = 4u * 1024u * 1024u;
constexpr double kDefaultResolution = 0.05;  // [m] when a size-only map gives none

std::string fmt(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

double positive(const Field& f) {
  const double v = f.number();
  if (!(v > 0)) f.fail("must be positive, got " + f.render());
  return v;
}

double fraction(const Field& f) {
  const double v = f.number();
  if (v < 0 || v > 1) f.fail("must be between 0 and 1, got " + f.render());
  return v;
}

Vec2 point(const Field& f) {
  const auto v = f.numbers(2, "[x, y]");
  return {v[0], v[1]};
}

Pose2 pose(const Field& f) {
  const auto v = f.numbers(3, "[x, y, heading]");
  return {v[0], v[1], v[2]};
}

// Cells along one side of a size-only map: a whole number of cells, or refused.
int cells_along(const Field& f, double metres, double resolution) {
  const double cells = metres / resolution;
  const double whole = std::round(cells);
  if (std::abs(cells - whole) > 1e-6 * std::max(1.0, whole) || whole < 1) {
    f.fail("must be a whole number of cells of map.resolution (" + fmt(resolution) + " m), got " +
           fmt(metres) + " m = " + fmt(cells) + " cells");
  }
  if (whole > kMaxMapCells) f.fail("is too large: " + fmt(whole) + " cells");
  return static_cast<int>(whole);
}

// The occupancy image of map.image, with map_server's thresholds, checked against map.size.
OccupancyGrid grid_from_image_keys(const Mapping& map, const Field& image,
                                   const std::filesystem::path& base_dir, double resolution,
                                   const Vec2& origin) {
  ImageThresholds thresholds;
  if (const auto f = map.optional("negate")) {
    const long long v = f->integer();
    if (v != 0 && v != 1) f->fail("must be 0 or 1, got " + f->render());
    thresholds.negate = v == 1;
  }
  if (const auto f = map.optional("occupied_thresh")) thresholds.occupied_thresh = fraction(*f);
  if (const auto f = map.optional("free_thresh")) thresholds.free_thresh = fraction(*f);
  if (!(thresholds.free_thresh < thresholds.occupied_thresh)) {
    throw ScenarioError(map.self().file, "map.free_thresh",
                        "must be below map.occupied_thresh (" + fmt(thresholds.occupied_thresh) +
                            "), got " + fmt(thresholds.free_thresh));
  }
  const std::filesystem::path path = base_dir / image.text();
  GrayImage picture;
  try {
    picture = read_map_image(path);
  } catch (const MapImageError& e) {
    image.fail("image '" + path.string() + "': " + e.what());
  }
  OccupancyGrid grid = grid_from_image(picture, resolution, origin, thresholds);
  if (const auto size = map.optional("size")) {
    const auto v = size->numbers(2, "[width, height]");
    const Vec2 actual = grid.size_m();
    if (std::abs(v[0] - actual.x()) > 0.5 * resolution ||
        std::abs(v[1] - actual.y()) > 0.5 * resolution) {
      size->fail("[" + fmt(v[0]) + ", " + fmt(v[1]) + "] does not match the image '" +
                 path.string() + "' (" + std::to_string(grid.width()) + " x " +
                 std::to_string(grid.height()) + " pixels = " + fmt(actual.x()) + " x " +
                 fmt(actual.y()) + " m at " + fmt(resolution) + " m)");
    }
  }
  return grid;
}

// An empty grid of map.size, a whole number of cells on each side.
OccupancyGrid grid_from_size(const Mapping& map, const Field& size, double resolution,
                             const Vec2& origin) {
  for (const char* key : {"negate", "occupied_thresh", "free_thresh"}) {
    if (const auto f = map.optional(key)) f->fail("only applies with map.image");
  }
  const auto v = size.numbers(2, "[width, height]");
  if (!(v[0] > 0) || !(v[1] > 0)) size.fail("must be positive, got " + size.render());
  const int w = cells_along(size, v[0], resolution);
  const int h = cells_along(size, v[1], resolution);
  if (static_cast<long>(w) * h > kMaxMapCells) {
    size.fail("is too large: " + std::to_string(w) + " x " + std::to_string(h) +
              " cells, more than " + std::to_string(kMaxMapCells));
  }
  return OccupancyGrid(w, h, resolution, origin);
}

// map.obstacles, painted onto the grid and kept as written.
void paint_obstacles(const Mapping& map, OccupancyGrid& grid, std::vector<Box>& boxes) {
  const auto f = map.optional("obstacles");
  if (!f) return;
  for (const Field& item : f->items()) {
    const Mapping box(item, {"center", "size"});
    Box b;
    b.center = point(box.required("center"));
    const Field size_field = box.required("size");
    b.size = point(size_field);
    if (!(b.size.x() > 0) || !(b.size.y() > 0)) {
      size_field.fail("must be positive, got " + size_field.render());
    }
    grid.paint_box(b.center, b.size);
    boxes.push_back(b);
  }
}

OccupancyGrid read_map(const Mapping& map, const std::filesystem::path& base_dir,
                       std::vector<Box>& boxes) {
  const auto image = map.optional("image");
  const auto size = map.optional("size");
  const auto resolution_field = map.optional("resolution");
  if (!image && !size) map.self().fail("needs an image or a size");
  if (image && !resolution_field) {
    throw ScenarioError(map.self().file, "map.resolution", "is required with map.image");
  }
  const double resolution = resolution_field ? positive(*resolution_field) : kDefaultResolution;
  if (resolution > kMaxResolution) {
    resolution_field->fail("must be at most " + fmt(kMaxResolution) + " m per cell, got " +
                           fmt(resolution) + " m");
  }

  Vec2 origin = Vec2::Zero();
  if (const auto f = map.optional("origin")) {
    const auto v = f->numbers(3, "[x, y, yaw]");
    if (v[2] != 0) f->fail("yaw must be 0 (rotated maps are not supported), got " + fmt(v[2]));
    origin = {v[0], v[1]};
  }

  OccupancyGrid grid = image ? grid_from_image_keys(map, *image, base_dir, resolution, origin)
                             : grid_from_size(map, *size, resolution, origin);
  paint_obstacles(map, grid, boxes);
  return grid;
}

// The range net.search has when a file gives none: NetSpec's own, kept above the robots' width
// (scenario.md: search > 2 r) for robots so large that its lower end would not be.
NetSpec default_net(double robot_radius) {
  NetSpec net;
  net.search_min = std::max(net.search_min, 2.0 * robot_radius + 0.05);
  net.search_max = std::max(net.search_max, 2.0 * net.search_min);
  return net;
}

void read_net(const Field& field, const std::string& display_name, Scenario& s) {
  s.net = default_net(s.robot_radius);
  // The default range ends within the map's diagonal (the bound of every net length), unless
  // the map is too small for even its lower end: that is then refused by name.
  const double diagonal = s.grid.size_m().norm();
  if (s.net.search_max > diagonal && diagonal > s.net.search_min) s.net.search_max = diagonal;
  config::read_into(field, s.net);
  if (s.net.length && !field.child("search").absent()) {
    log::get("core")->warn("{}: net.search is ignored: net.length is fixed at {} m", display_name,
                           *s.net.length);
  }
}

std::vector<ObjectSpec> read_objects(const Field& objects) {
  std::vector<ObjectSpec> out;
  for (const Field& item : objects.items()) {
    const Mapping object(item, {"position", "size", "mass"});
    ObjectSpec o;
    o.position = point(object.required("position"));
    if (const auto f = object.optional("size")) o.size = f->number();
    if (const auto f = object.optional("mass")) o.mass = f->number();
    out.push_back(o);
  }
  return out;
}

}  // namespace

OccupancyGrid load_map_file(const std::filesystem::path& file) {
  const Field root = config::load_file(file);
  if (root.absent()) throw ScenarioError(file.string(), "", "the file is empty");
  const Mapping map(
      root, {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  if (!map.has("image")) map.self().fail("needs an image (a map_server map file)");
  if (const auto mode = map.optional("mode"); mode && mode->text() != "trinary") {
    mode->fail("only map_server's \"trinary\" mode is read, got \"" + mode->text() + "\"");
  }
  std::vector<Box> boxes;
  return read_map(map, file.parent_path(), boxes);
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& display_name,
                        const std::filesystem::path& base_dir, const RobotDescription& described) {
  if (yaml_text.size() > kMaxFileBytes) {
    throw ScenarioError(display_name, "", "the file is larger than 4 MiB");
  }
  const Field root = config::load_text(yaml_text, display_name);
  if (root.absent()) throw ScenarioError(display_name, "", "the file is empty");
  const Mapping top(root, {"name", "map", "objects", "start", "goal", "robot", "net", "planner"});

  Scenario s;
  s.name = top.required("name").text();

  RobotSpec robot;
  robot.radius = described.radius;  // a file without robot.radius means the robot it runs on
  s.net_anchor_back = described.footprint_back;
  config::read_into(top.self().child("robot"), robot);
  s.robot_radius = robot.radius;

  s.grid = read_map(
      Mapping(top.required("map"), {"image", "resolution", "origin", "negate", "occupied_thresh",
                                    "free_thresh", "size", "obstacles"}),
      base_dir, s.obstacles);
  s.objects = read_objects(top.required("objects"));

  for (const char* which : {"start", "goal"}) {
    const Mapping poses(top.required(which), {"left", "right"});
    const bool start = std::string(which) == "start";
    (start ? s.start_left : s.goal_left) = pose(poses.required("left"));
    (start ? s.start_right : s.goal_right) = pose(poses.required("right"));
  }

  read_net(top.self().child("net"), display_name, s);
  s.planner.safety_margin = s.robot_radius;  // gamma defaults to robot.radius
  config::read_into(top.self().child("planner"), s.planner);

  validate_and_finish(s, display_name);
  return s;
}

Scenario load_scenario(const std::filesystem::path& file, const RobotDescription& described) {
  const std::string display = file.string();
  if (const std::string why = input::file_problem(file); !why.empty()) {
    throw ScenarioError(display, "", why);  // worded as every program words it
  }
  std::error_code ec;
  if (std::filesystem::file_size(file, ec) > kMaxFileBytes) {
    throw ScenarioError(display, "", "the file is larger than 4 MiB");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(display, "", "cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  Scenario s = parse_scenario(ss.str(), display, file.parent_path(), described);
  s.source = file;
  return s;
}

}  // namespace duo::core
