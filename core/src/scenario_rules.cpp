// The rules of ../shared/spec/scenario.md that a scenario must pass, whether it was read from a
// file or built in memory, and the object circles computed from it.
#include <cmath>
#include <sstream>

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
  void non_negative(const std::string& key, double v) const {
    finite(key, v);
    if (v < 0) fail(key, "must not be negative, got " + fmt(v));
  }
  void finite_point(const std::string& key, const Vec2& p) const {
    if (!p.allFinite()) fail(key, "must be finite numbers, got [" + fmt(p.x()) + ", " + fmt(p.y()) + "]");
  }
  void net_length(const std::string& key, double v) const {
    positive(key, v);
    if (!(v > 2 * s_.robot_radius)) {
      fail(key, "must exceed 2 * robot.radius = " + fmt(2 * s_.robot_radius) + " m, got " +
                    fmt(v) + " m");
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
      fail(key, "must be finite numbers, got [" + fmt(p.x) + ", " + fmt(p.y) + ", " + fmt(p.phi) +
                    "]");
    }
    if (!s_.grid.contains(p.position())) fail(key, fmt(p.position()) + " lies outside the map " + bounds());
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
    return "[" + fmt(lo.x()) + ", " + fmt(hi.x()) + "] x [" + fmt(lo.y()) + ", " + fmt(hi.y()) + "]";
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

}  // namespace

namespace {
// The refusal is one line of stderr, whatever a file puts in its key names or values.
std::string one_line(std::string s) {
  for (auto& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}
}  // namespace

ScenarioError::ScenarioError(const std::string& file, const std::string& key_path,
                             const std::string& what)
    : std::runtime_error(one_line("error: " + file + (key_path.empty() ? "" : ": " + key_path) +
                                  ": " + what)),
      file_(file),
      key_path_(key_path) {}

const char* to_string(ExpansionCost e) {
  switch (e) {
    case ExpansionCost::kUShape: return "u_shape";
    case ExpansionCost::kNone: return "none";
    case ExpansionCost::kFixed: return "fixed";
  }
  return "?";
}

std::optional<ExpansionCost> expansion_from_string(const std::string& s) {
  if (s == "u_shape") return ExpansionCost::kUShape;
  if (s == "none") return ExpansionCost::kNone;
  if (s == "fixed") return ExpansionCost::kFixed;
  return std::nullopt;
}

void validate_and_finish(Scenario& s, const std::string& display_name) {
  const Rules rules(s, display_name);
  if (!valid_name(s.name)) {
    rules.fail("name", "must be letters, digits, '_', '.' or '-', got '" + s.name + "'");
  }
  if (s.grid.width() <= 0 || s.grid.height() <= 0) rules.fail("map", "the map is empty");

  rules.positive("robot.radius", s.robot_radius);

  // Planner options (the YAML reader checked their types; these are their ranges).
  const PlannerOptions& p = s.planner;
  if (p.N && *p.N < 2) rules.fail("planner.N", "must be at least 2, got " + std::to_string(*p.N));
  rules.positive("planner.safety_margin", p.safety_margin);
  rules.positive("planner.step_length_max", p.step_length_max);
  rules.positive("planner.step_turn_max", p.step_turn_max);
  rules.positive("planner.step_time", p.step_time);
  if (p.iterations < 1) {
    rules.fail("planner.iterations", "must be at least 1, got " + std::to_string(p.iterations));
  }
  const Weights& w = p.weights;
  const std::pair<const char*, double> weights[] = {
      {"t1", w.t1}, {"t2", w.t2}, {"K1", w.K1}, {"K2", w.K2}, {"K3", w.K3},
      {"kd1", w.kd1}, {"kd2", w.kd2}, {"b1", w.b1}, {"b2", w.b2}, {"b3", w.b3},
      {"a1", w.a1}, {"a2", w.a2}, {"a3", w.a3}, {"a4", w.a4}};
  for (const auto& [key, value] : weights) {
    rules.non_negative(std::string("planner.weights.") + key, value);
  }

  // The net.
  if (s.net.length) rules.net_length("net.length", *s.net.length);
  rules.net_length("net.search", s.net.search_min);
  rules.net_length("net.search", s.net.search_max);
  if (!(s.net.search_min < s.net.search_max)) {
    rules.fail("net.search", "must be increasing, got [" + fmt(s.net.search_min) + ", " +
                                 fmt(s.net.search_max) + "]");
  }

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
    if (o.mass) rules.positive(key + ".mass", *o.mass);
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
    const std::string who = c.objects.size() == 1
                                ? "its circle"
                                : "the circle of " + Rules::objects_of(c);
    const ObstacleHit hit = nearest_obstacle(s.grid, c.center, c.radius);
    if (hit.distance <= c.radius) {
      rules.fail(key, who + " (centre " + fmt(c.center) + ", radius " + fmt(c.radius) +
                          " m with the safety margin) touches " + rules.describe(hit));
    }
    if (2 * c.radius > span) {
      rules.fail(s.net.length ? "net.length" : "net.search",
                 "the net (" + fmt(span) + " m) cannot span the circle of " +
                     Rules::objects_of(c) + " (" + fmt(2 * c.radius) + " m across)");
    }
  }
}

}  // namespace duo::core
