#include "duo/sim/trace.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace duo::sim {
namespace {

nlohmann::json robot_json(const RobotState& r) {
  return {{"x", r.pose.x},
          {"y", r.pose.y},
          {"phi", r.pose.phi},
          {"v", r.v},
          {"omega", r.omega},
          {"wheel_angle", {r.wheels[0].angle, r.wheels[1].angle}},
          {"wheel_velocity", {r.wheels[0].velocity, r.wheels[1].velocity}},
          {"wheel_torque", {r.wheels[0].torque, r.wheels[1].torque}}};
}

}  // namespace

TraceWriter::TraceWriter(const std::filesystem::path& path, const std::string& scenario,
                         const World& world, const std::vector<ObjectSetup>& objects)
    : path_(path), out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write the trace file " + path.string());
  nlohmann::json sizes = nlohmann::json::array();
  for (const auto& o : objects) sizes.push_back({{"size", o.size}, {"mass", o.mass}});
  nlohmann::json boxes = nlohmann::json::array();
  for (const auto& b : world.static_boxes()) {
    boxes.push_back({b.center.x(), b.center.y(), b.size.x(), b.size.y()});
  }
  const nlohmann::json header = {{"type", "header"},
                                 {"format", "tetherduo-sim-trace/1"},
                                 {"scenario", scenario},
                                 {"step", world.step_size()},
                                 {"net_length", world.net_length()},
                                 {"net_links", world.net_links()},
                                 {"objects", sizes},
                                 {"static_boxes", boxes}};
  out_ << header.dump() << '\n';
}

void TraceWriter::write(const World& world) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : world.objects()) {
    objects.push_back({o.position.x(), o.position.y(), o.yaw, o.in_net});
  }
  nlohmann::json net = nlohmann::json::array();
  for (const auto& p : world.net_points()) net.push_back({p.x(), p.y()});
  const ContactCounts c = world.contacts();
  const nlohmann::json line = {{"t", world.time()},
                               {"left", robot_json(world.robot(Side::kLeft))},
                               {"right", robot_json(world.robot(Side::kRight))},
                               {"objects", objects},
                               {"net", net},
                               {"contacts",
                                {{"robot_robot", c.robot_robot},
                                 {"robot_obstacle", c.robot_obstacle},
                                 {"robot_object", c.robot_object}}}};
  out_ << line.dump() << '\n';
  if (!out_) throw std::runtime_error("writing the trace file " + path_.string() + " failed");
  ++samples_;
}

void TraceWriter::write_reset(const World& world, const std::string& who, std::uint64_t count) {
  const nlohmann::json line = {
      {"type", "reset"}, {"t", world.time()}, {"reset", count}, {"by", who}};
  out_ << line.dump() << '\n';
  if (!out_) throw std::runtime_error("writing the trace file " + path_.string() + " failed");
}

}  // namespace duo::sim
