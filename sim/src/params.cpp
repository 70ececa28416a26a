#include "duo/sim/params.hpp"

#include <cmath>

#include "duo/common/config.hpp"

namespace duo::sim {
namespace {

void require_positive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string(name) + " must be a positive number, got " +
                                std::to_string(v));
  }
}
void require_non_negative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0) {
    throw std::invalid_argument(std::string(name) + " must be zero or positive, got " +
                                std::to_string(v));
  }
}

}  // namespace

void RobotParams::validate() const {
  require_positive(mass, "robot.mass");
  require_positive(inertia, "robot.inertia");
  if (inertia <= mass * com_offset * com_offset) {
    throw std::invalid_argument("robot.inertia (about the axle) must exceed mass * com_offset^2");
  }
  require_positive(wheel_radius, "robot.wheel_radius");
  require_positive(wheel_separation, "robot.wheel_separation");
  if (!std::isfinite(com_offset)) throw std::invalid_argument("robot.com_offset must be finite");
  if (!(footprint_back < 0.0 && footprint_front > 0.0)) {
    throw std::invalid_argument(
        "robot.footprint_back must be negative and robot.footprint_front positive (the axle "
        "lies inside the footprint)");
  }
  require_positive(footprint_half_width, "robot.footprint_half_width");
  if (wheel_separation / 2 > footprint_half_width) {
    throw std::invalid_argument("robot.wheel_separation is wider than the footprint");
  }
  require_non_negative(traction_friction, "robot.traction_friction");
  require_non_negative(lateral_friction, "robot.lateral_friction");
  require_non_negative(rolling_resistance, "robot.rolling_resistance");
  require_non_negative(body_friction, "robot.body_friction");
}

void NetParams::validate() const {
  require_positive(link_length, "net.link_length");
  require_positive(link_width, "net.link_width");
  require_positive(link_mass, "net.link_mass");
  require_non_negative(joint_damping, "net.joint_damping");
  require_non_negative(floor_friction, "net.floor_friction");
}

void ObjectParams::validate() const {
  require_positive(default_mass, "objects.default_mass");
  require_non_negative(floor_friction, "objects.floor_friction");
  require_non_negative(contact_friction, "objects.contact_friction");
}

void SimParams::validate() const {
  require_positive(step, "step");
  if (step > 0.01) throw std::invalid_argument("step must be at most 0.01 s, got " +
                                               std::to_string(step));
  require_positive(gravity, "gravity");
  if (velocity_iterations < 1 || position_iterations < 1) {
    throw std::invalid_argument("velocity_iterations and position_iterations must be >= 1");
  }
  require_positive(wall_thickness, "wall_thickness");
  robot.validate();
  net.validate();
  objects.validate();
}

void read_params(config::Section& s, SimParams& p) {
  s.read("step", p.step);
  s.read("gravity", p.gravity);
  s.read("velocity_iterations", p.velocity_iterations);
  s.read("position_iterations", p.position_iterations);
  s.read("wall_thickness", p.wall_thickness);
  auto r = s.section("robot");
  r.read("mass", p.robot.mass);
  r.read("inertia", p.robot.inertia);
  r.read("wheel_radius", p.robot.wheel_radius);
  r.read("wheel_separation", p.robot.wheel_separation);
  r.read("com_offset", p.robot.com_offset);
  r.read("footprint_back", p.robot.footprint_back);
  r.read("footprint_front", p.robot.footprint_front);
  r.read("footprint_half_width", p.robot.footprint_half_width);
  r.read("traction_friction", p.robot.traction_friction);
  r.read("lateral_friction", p.robot.lateral_friction);
  r.read("rolling_resistance", p.robot.rolling_resistance);
  r.read("body_friction", p.robot.body_friction);
  r.finish();
  auto n = s.section("net");
  n.read("link_length", p.net.link_length);
  n.read("link_width", p.net.link_width);
  n.read("link_mass", p.net.link_mass);
  n.read("joint_damping", p.net.joint_damping);
  n.read("floor_friction", p.net.floor_friction);
  n.finish();
  auto o = s.section("objects");
  o.read("default_mass", p.objects.default_mass);
  o.read("floor_friction", p.objects.floor_friction);
  o.read("contact_friction", p.objects.contact_friction);
  o.finish();
  s.finish();
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(s.file(), s.path(), e.what());
  }
}

}  // namespace duo::sim
