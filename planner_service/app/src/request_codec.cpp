#include "duo/planner_service/request_codec.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "duo/common/config/fields.hpp"

namespace duo::planner_service {
namespace {

// The order of PlanTask_Request.weights (PlanTask.idl), for encoding and decoding alike.
template <typename W>  // core::Weights or const core::Weights
auto weight_slots(W& w) {
  return std::array{&w.t1, &w.t2, &w.K1, &w.K2, &w.K3, &w.kd1, &w.kd2,
                    &w.b1, &w.b2, &w.b3, &w.a1, &w.a2, &w.a3,  &w.a4};
}
using WeightSlots = decltype(weight_slots(std::declval<core::Weights&>()));
constexpr std::size_t kWeightCount = std::tuple_size_v<WeightSlots>;

void check_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw BadRequest(field + ": must be a finite number");
}

core::Pose2 pose(const duo_msgs::msg::Pose2D& p, const std::string& field) {
  check_finite(p.x(), field + ".x");
  check_finite(p.y(), field + ".y");
  check_finite(p.phi(), field + ".phi");
  return {p.x(), p.y(), p.phi()};
}

duo_msgs::msg::Pose2D pose_msg(const core::Pose2& p) {
  duo_msgs::msg::Pose2D m;
  m.x(p.x);
  m.y(p.y);
  m.phi(p.phi);
  return m;
}

std::vector<double> weights_vector(const core::Weights& w) {
  std::vector<double> out;
  for (const double* v : weight_slots(w)) out.push_back(*v);
  return out;
}

// --- the steps of decode_request, in the order they run -------------------------------------

// Sizes and the service's limits: nothing the request asks for is allocated before this.
void check_grid_size(const duo_msgs::srv::PlanTask_Request& r, const RequestLimits& limits) {
  const auto& info = r.grid().info();
  const std::uint64_t cells = static_cast<std::uint64_t>(info.width()) * info.height();
  if (info.width() == 0 || info.height() == 0) {
    throw BadRequest("grid: width and height must be positive");
  }
  if (cells > static_cast<std::uint64_t>(limits.max_grid_cells)) {
    throw BadRequest("grid: " + std::to_string(info.width()) + "x" + std::to_string(info.height()) +
                     " = " + std::to_string(cells) + " cells exceeds the service's limit of " +
                     std::to_string(limits.max_grid_cells));
  }
  if (r.grid().data().size() != cells) {
    throw BadRequest("grid.data: " + std::to_string(r.grid().data().size()) +
                     " cells, but width x height is " + std::to_string(cells));
  }
}

void check_counts(const duo_msgs::srv::PlanTask_Request& r, const RequestLimits& limits) {
  if (r.objects().size() > static_cast<std::size_t>(limits.max_objects)) {
    throw BadRequest("objects: " + std::to_string(r.objects().size()) +
                     " exceeds the service's limit of " + std::to_string(limits.max_objects));
  }
  if (r.obstacles().size() > static_cast<std::size_t>(limits.max_obstacles)) {
    throw BadRequest("obstacles: " + std::to_string(r.obstacles().size()) +
                     " exceeds the service's limit of " + std::to_string(limits.max_obstacles));
  }
  if (r.n_points() < 0 || r.n_points() > limits.max_N) {
    throw BadRequest("n_points: " + std::to_string(r.n_points()) + " is outside [0, " +
                     std::to_string(limits.max_N) + "] (0 = auto)");
  }
  if (r.iterations() < 1 || r.iterations() > limits.max_iterations) {
    throw BadRequest("iterations: " + std::to_string(r.iterations()) + " is outside [1, " +
                     std::to_string(limits.max_iterations) + "]");
  }
  if (r.weights().size() != kWeightCount) {
    throw BadRequest("weights: expected " + std::to_string(kWeightCount) + " values, got " +
                     std::to_string(r.weights().size()));
  }
  if (r.max_time() < 0 || !std::isfinite(r.max_time())) {
    throw BadRequest("max_time: must be a finite number >= 0");
  }
}

// The options a scenario's robot:, net: and planner: sections hold, checked by the same field
// lists as a file's (scenario.hpp). Throws config::ConfigError.
core::PlannerOptions decode_planner(const duo_msgs::srv::PlanTask_Request& r,
                                    const std::string& where) {
  core::PlannerOptions p;
  if (r.n_points() > 0) p.N = r.n_points();
  p.safety_margin = r.safety_margin();
  p.step_length_max = r.step_length_max();
  p.step_turn_max = r.step_turn_max();
  p.step_time = r.step_time();
  p.iterations = r.iterations();
  const auto expansion = config::enum_from_name<core::ExpansionCost>(r.expansion());
  if (!expansion) {
    throw BadRequest("expansion: must be one of " + config::enum_names<core::ExpansionCost>() +
                     ", got '" + r.expansion() + "'");
  }
  p.expansion = *expansion;
  const auto slots = weight_slots(p.weights);
  for (std::size_t i = 0; i < kWeightCount; ++i) *slots[i] = r.weights()[i];
  config::validate(p, where, "planner");
  return p;
}

core::NetSpec decode_net(const duo_msgs::srv::PlanTask_Request& r, const std::string& where) {
  core::NetSpec net;
  if (!r.net_auto()) net.length = r.net_length();
  net.search_min = r.net_search_min();
  net.search_max = r.net_search_max();
  config::validate(net, where, "net");
  return net;
}

double decode_robot_radius(const duo_msgs::srv::PlanTask_Request& r, const std::string& where) {
  const core::RobotSpec robot{r.robot_radius()};
  config::validate(robot, where, "robot");
  return robot.radius;
}

core::OccupancyGrid decode_grid(const duo_msgs::srv::PlanTask_Request& r) {
  const auto& info = r.grid().info();
  const double res = r.grid_resolution();
  check_finite(res, "grid_resolution");
  check_finite(info.origin().position().x(), "grid.info.origin.position.x");
  check_finite(info.origin().position().y(), "grid.info.origin.position.y");
  if (!(res > 0)) throw BadRequest("grid_resolution: must be positive");
  core::OccupancyGrid grid;
  try {
    grid = core::OccupancyGrid(static_cast<int>(info.width()), static_cast<int>(info.height()), res,
                               {info.origin().position().x(), info.origin().position().y()});
  } catch (const std::invalid_argument& e) {
    throw BadRequest(std::string("grid: ") + e.what());
  }
  for (std::uint32_t iy = 0; iy < info.height(); ++iy) {
    for (std::uint32_t ix = 0; ix < info.width(); ++ix) {
      // ROS 2 occupancy: 0 free, 100 occupied, -1 unknown; as map_server, unknown is an
      // obstacle to us (scenario.md), and so is anything above zero.
      const auto v = r.grid().data()[static_cast<std::size_t>(iy) * info.width() + ix];
      if (v != 0) grid.set_occupied(static_cast<int>(ix), static_cast<int>(iy), true);
    }
  }
  return grid;
}

std::vector<core::Box> decode_obstacles(const duo_msgs::srv::PlanTask_Request& r) {
  std::vector<core::Box> boxes;
  for (std::size_t i = 0; i < r.obstacles().size(); ++i) {
    const auto& b = r.obstacles()[i];
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    check_finite(b.center_x(), f + ".center_x");
    check_finite(b.center_y(), f + ".center_y");
    check_finite(b.width(), f + ".width");
    check_finite(b.height(), f + ".height");
    boxes.push_back({{b.center_x(), b.center_y()}, {b.width(), b.height()}});
  }
  return boxes;
}

std::vector<core::ObjectSpec> decode_objects(const duo_msgs::srv::PlanTask_Request& r) {
  std::vector<core::ObjectSpec> objects;
  for (std::size_t i = 0; i < r.objects().size(); ++i) {
    const auto& o = r.objects()[i];
    const std::string f = "objects[" + std::to_string(i) + "]";
    check_finite(o.x(), f + ".x");
    check_finite(o.y(), f + ".y");
    check_finite(o.size(), f + ".size");
    check_finite(o.mass(), f + ".mass");
    core::ObjectSpec spec;
    spec.position = {o.x(), o.y()};
    spec.size = o.size();
    if (o.mass() >= 0) spec.mass = o.mass();  // -1: the simulator's default
    objects.push_back(spec);
  }
  return objects;
}

core::Scenario decode_scenario(const duo_msgs::srv::PlanTask_Request& r,
                               const RequestLimits& limits) {
  check_grid_size(r, limits);
  check_counts(r, limits);
  const std::string where = "request " + r.request_id();
  core::Scenario s;
  s.name = r.name();
  s.robot_radius = decode_robot_radius(r, where);
  s.net = decode_net(r, where);
  s.planner = decode_planner(r, where);
  s.grid = decode_grid(r);
  s.obstacles = decode_obstacles(r);  // validate_and_finish paints them onto the grid
  s.objects = decode_objects(r);
  s.start_left = pose(r.start_left(), "start_left");
  s.start_right = pose(r.start_right(), "start_right");
  s.goal_left = pose(r.goal_left(), "goal_left");
  s.goal_right = pose(r.goal_right(), "goal_right");
  core::validate_and_finish(s, where);  // every rule of scenario.md, as for a file
  return s;
}

}  // namespace

duo_msgs::srv::PlanTask_Request encode_request(const core::Scenario& s,
                                               const std::string& request_id, double max_time_s) {
  duo_msgs::srv::PlanTask_Request r;
  r.request_id(request_id);
  r.name(s.name);

  auto& grid = r.grid();
  grid.header().frame_id("map");
  grid.info().resolution(static_cast<float>(s.grid.resolution()));
  grid.info().width(static_cast<uint32_t>(s.grid.width()));
  grid.info().height(static_cast<uint32_t>(s.grid.height()));
  grid.info().origin().position().x(s.grid.origin().x());
  grid.info().origin().position().y(s.grid.origin().y());
  grid.info().origin().orientation().w(1.0);
  grid.data().resize(s.grid.cells().size());
  for (std::size_t i = 0; i < s.grid.cells().size(); ++i) {
    grid.data()[i] = s.grid.cells()[i] != 0 ? 100 : 0;
  }
  r.grid_resolution(s.grid.resolution());

  for (const auto& b : s.obstacles) {
    duo_msgs::msg::Box m;
    m.center_x(b.center.x());
    m.center_y(b.center.y());
    m.width(b.size.x());
    m.height(b.size.y());
    r.obstacles().push_back(m);
  }
  for (const auto& o : s.objects) {
    duo_msgs::msg::ObjectSpec m;
    m.x(o.position.x());
    m.y(o.position.y());
    m.size(o.size);
    m.mass(o.mass.value_or(-1.0));
    r.objects().push_back(m);
  }
  r.start_left(pose_msg(s.start_left));
  r.start_right(pose_msg(s.start_right));
  r.goal_left(pose_msg(s.goal_left));
  r.goal_right(pose_msg(s.goal_right));
  r.robot_radius(s.robot_radius);
  r.net_auto(!s.net.length.has_value());
  r.net_length(s.net.length.value_or(0.0));
  r.net_search_min(s.net.search_min);
  r.net_search_max(s.net.search_max);
  r.n_points(s.planner.N.value_or(0));
  r.safety_margin(s.planner.safety_margin);
  r.step_length_max(s.planner.step_length_max);
  r.step_turn_max(s.planner.step_turn_max);
  r.step_time(s.planner.step_time);
  r.iterations(s.planner.iterations);
  r.expansion(core::to_string(s.planner.expansion));
  r.weights(weights_vector(s.planner.weights));
  r.max_time(max_time_s);
  return r;
}

core::Scenario decode_request(const duo_msgs::srv::PlanTask_Request& r,
                              const RequestLimits& limits) {
  try {
    return decode_scenario(r, limits);
  } catch (const config::ConfigError& e) {
    throw BadRequest(e.what());  // the scenario reader's one line, naming the key
  }
}

}  // namespace duo::planner_service
