#include "duo/planner/plan_path.hpp"

#include "duo/core/geometry.hpp"

namespace duo::planner {
namespace {

RobotPath robot_path_of(const core::Trajectory& t) {
  RobotPath p;
  p.reserve(t.size());
  for (const core::TrajectoryPoint& s : t) {
    const double phi = p.empty() ? s.phi : p.back()[2] + core::wrap_angle(s.phi - p.back()[2]);
    p.emplace_back(s.x, s.y, phi);
  }
  return p;
}

}  // namespace

DuoPath path_of(const core::Plan& plan) {
  return {robot_path_of(plan.left), robot_path_of(plan.right)};
}

}  // namespace duo::planner
