// The rules of ../shared/spec/scenario.md that a scenario must pass, whether it was read from a
// file or built in memory, and the object circles computed from it.
#include <cmath>
#include <sstream>

#include "duo/common/config/fields.hpp"
#include "duo/core/obstacle_distance.hpp"
#include "duo/core/scenario.hpp"

namespace duo::core {
namespace {

std::string fmt(double v) {
  std::ostringstream ss;
  ss.precision(4);
  ss << v;
  return ss.str();
}

std::string fmt(const Vec2& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; }

class Rules {
 public:
  Rules(const Scenario& s, std::string file) : s_(s), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(file_, key, what);
  }
  void finite(const std::string& key, double v) const {
    if (!std::isfinite(v)) fail(key, "must be a finite number, got " + fmt(v));
  }
  void positive(const std::string& key, double v) const {
    finite(key, v);
    if (!(v > 0)) fail(key, "must be positive, got " + fmt(v));
  }
  void finite_point(const std::string& key, const Vec2& p) const {
    if (!p.allFinite())
      fail(key, "must be finite numbers, got [" + fmt(p.x()) + ", " + fmt(p.y()) + "]");
  }
  // A rule across sections (net and robot), so it is stated here rather than in a field list.
  void net_length(const std::string& key, double v) const {
    if (!(v > 2 * s_.robot_radius)) {
      fail(key, "must exceed 2 * robot.radius = " + fmt(2 * s_.robot_radius) + " m, got " + fmt(v) +
                    " m");
    }
  }

  //! "the map's edge", "map.obstacles[2]" or "an obstacle of the map image at (x, y)".
  std::string describe(const ObstacleHit& hit) const {
    if (hit.map_edge) return "the edge of the map";
    const Vec2 c = s_.grid.cell_center(hit.cell.x(), hit.cell.y());
    for (std::size_t i = 0; i < s_.obstacles.size(); ++i) {
      const Box& b = s_.obstacles[i];
      const Vec2 lo = b.center - 0.5 * b.size, hi = b.center + 0.5 * b.size;
      if (c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y()) {
        return "the obstacle map.obstacles[" + std::to_string(i) + "]";
      }
    }
    return "the obstacle cell of the map image at " + fmt(c);
  }

  void pose(const std::string& key, Pose2& p) const {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.phi)) {
      fail(key,
           "must be finite numbers, got [" + fmt(p.x) + ", " + fmt(p.y) + ", " + fmt(p.phi) + "]");
    }
    if (!s_.grid.contains(p.position()))
      fail(key, fmt(p.position()) + " lies outside the map " + bounds());
    p.phi = wrap_angle(p.phi);
    const double margin = s_.planner.safety_margin;
    const ObstacleHit hit = nearest_obstacle(s_.grid, p.position(), margin);
    if (hit.distance == 0) {
      fail(key, fmt(p.position()) + " lies inside " + describe(hit));
    }
    if (hit.distance < margin) {
      fail(key, fmt(p.position()) + " lies " + fmt(hit.distance) + " m from " + describe(hit) +
                    ", closer than planner.safety_margin (" + fmt(margin) + " m)");
    }
  }

  std::string bounds() const {
    const Vec2 lo = s_.grid.origin(), hi = s_.grid.origin() + s_.grid.size_m();
    return "[" + fmt(lo.x()) + ", " + fmt(hi.x()) + "] x [" + fmt(lo.y()) + ", " + fmt(hi.y()) +
           "]";
  }

  static std::string objects_of(const Circle& c) {
    std::string out;
    for (std::size_t k = 0; k < c.objects.size(); ++k) {
      if (k) out += k + 1 == c.objects.size() ? " and " : ", ";
      out += "objects[" + std::to_string(c.objects[k]) + "]";
    }
    return out;
  }

 private:
  const Scenario& s_;
  std::string file_;
};

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// The bounds of scenario.hpp (kMax...): what no task needs and every reader refuses, before
// anything sized by them is built (docs/configuration.md, "Bounds").
void check_bounds(const Rules& rules, const Scenario& s) {
  if (s.grid.resolution() > kMaxResolution) {
    rules.fail("map.resolution", "must be at most " + fmt(kMaxResolution) + " m per cell, got " +
                                     fmt(s.grid.resolution()) + " m");
  }
  const Vec2 size = s.grid.size_m();
  if (size.x() > kMaxMapSide || size.y() > kMaxMapSide) {
    rules.fail("map", "must be at most " + fmt(kMaxMapSide) + " m a side, got " + fmt(size.x()) +
                          " x " + fmt(size.y()) + " m");
  }
  if (s.objects.size() > static_cast<std::size_t>(kMaxObjects)) {
    rules.fail("objects", "has " + std::to_string(s.objects.size()) + " objects, more than " +
                              std::to_string(kMaxObjects));
  }
  if (s.obstacles.size() > static_cast<std::size_t>(kMaxObstacles)) {
    rules.fail("map.obstacles", "has " + std::to_string(s.obstacles.size()) +
                                    " obstacles, more than " + std::to_string(kMaxObstacles));
  }
  // Both robots stay on the map, so no net longer than its diagonal can ever be stretched: a
  // longer one is a typo (1450 for 1.45) that would cost the simulator a link per 10 cm.
  const double diagonal = size.norm();
  const std::string within = "must be at most the map's diagonal (" + fmt(diagonal) + " m), got ";
  if (s.net.length && *s.net.length > diagonal) {
    rules.fail("net.length", within + fmt(*s.net.length) + " m");
  }
  if (!s.net.length && s.net.search_max > diagonal) {
    rules.fail("net.search",
               within + "[" + fmt(s.net.search_min) + ", " + fmt(s.net.search_max) + "] m");
  }
}

}  // namespace

void validate_and_finish(Scenario& s, const std::string& display_name) {
  const Rules rules(s, display_name);
  if (!valid_name(s.name)) {
    rules.fail("name", "must be letters, digits, '_', '.' or '-', got '" + s.name + "'");
  }
  if (s.grid.width() <= 0 || s.grid.height() <= 0) rules.fail("map", "the map is empty");
  check_bounds(rules, s);

  // The ranges of the options (their field lists in scenario.hpp), as the reader applies them.
  config::validate(RobotSpec{s.robot_radius}, display_name, "robot");
  config::validate(s.net, display_name, "net");
  config::validate(s.planner, display_name, "planner");
  const PlannerOptions& p = s.planner;

  // The net spans more than the two robots side by side.
  if (s.net.length) rules.net_length("net.length", *s.net.length);
  rules.net_length("net.search", s.net.search_min);
  rules.net_length("net.search", s.net.search_max);

  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string key = "map.obstacles[" + std::to_string(i) + "]";
    rules.finite_point(key + ".center", s.obstacles[i].center);
    rules.finite_point(key + ".size", s.obstacles[i].size);
    if (!(s.obstacles[i].size.x() > 0) || !(s.obstacles[i].size.y() > 0)) {
      rules.fail(key + ".size", "must be positive, got " + fmt(s.obstacles[i].size));
    }
    // A scenario built in memory may list boxes without painting them; painting is idempotent.
    s.grid.paint_box(s.obstacles[i].center, s.obstacles[i].size);
  }

  // Objects.
  if (s.objects.empty()) rules.fail("objects", "needs at least one object");
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const std::string key = "objects[" + std::to_string(i) + "]";
    const ObjectSpec& o = s.objects[i];
    rules.finite_point(key + ".position", o.position);
    rules.positive(key + ".size", o.size);
    if (o.mass) {
      rules.positive(key + ".mass", *o.mass);
      if (*o.mass > kMaxObjectMass) {
        rules.fail(key + ".mass",
                   "must be at most " + fmt(kMaxObjectMass) + " kg, got " + fmt(*o.mass) + " kg");
      }
    }
    if (!s.grid.contains(o.position)) {
      rules.fail(key + ".position", fmt(o.position) + " lies outside the map " + rules.bounds());
    }
  }

  // Start and goal poses: inside the map, clear of obstacles by the safety margin.
  rules.pose("start.left", s.start_left);
  rules.pose("start.right", s.start_right);
  rules.pose("goal.left", s.goal_left);
  rules.pose("goal.right", s.goal_right);

  // The paper's assumptions: (i) no circle touches an obstacle, (ii) the net spans each circle.
  s.circles = merge_object_circles(s.objects, p.safety_margin);
  const double span = s.net.length.value_or(s.net.search_max);
  for (const Circle& c : s.circles) {
    const std::string key = "objects[" + std::to_string(c.objects.front()) + "]";
    const std::string who =
        c.objects.size() == 1 ? "its circle" : "the circle of " + Rules::objects_of(c);
    const ObstacleHit hit = nearest_obstacle(s.grid, c.center, c.radius);
    if (hit.distance <= c.radius) {
      rules.fail(key, who + " (centre " + fmt(c.center) + ", radius " + fmt(c.radius) +
                          " m with the safety margin) touches " + rules.describe(hit));
    }
    if (2 * c.radius > span) {
      rules.fail(s.net.length ? "net.length" : "net.search",
                 "the net (" + fmt(span) + " m) cannot span the circle of " + Rules::objects_of(c) +
                     " (" + fmt(2 * c.radius) + " m across)");
    }
  }
}

}  // namespace duo::core
