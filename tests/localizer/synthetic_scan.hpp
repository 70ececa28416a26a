#pragma once
// Synthetic LDS-01 revolutions for the matcher's tests: each reading ray-cast on a scenario's
// grid (and on the other robot's cylinder) from where the scanner is at that reading's own
// instant, with Gaussian range noise; the odometry of the same motion, in a drifted frame.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "duo/common/robot_description.hpp"
#include "duo/core/distance_field.hpp"
#include "duo/core/raycast.hpp"
#include "duo/core/scenario.hpp"
#include "duo/localizer/odometry_history.hpp"
#include "duo/localizer/revolution.hpp"

namespace duo::test {

using Trajectory = std::function<core::Pose2(double)>;  // the robot's map pose at a time [s]

struct ScanOptions {
  MountPose scanner{RobotDescription{}.scanner};
  double noise{0.01};                     // [m] standard deviation of the range
  std::optional<core::Vec2> other_robot;  // its centre in the map, a cylinder of other_radius
  double other_radius{0.21};
  double outliers{0.0};  // fraction of readings replaced by a spurious shorter range
};

//! The shipped scenarios, every /work/shared/scenarios/*.yaml (DUO_SHARED_DIR), sorted.
inline std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(DUO_SHARED_DIR) + "/scenarios"))
    if (e.is_regular_file() && e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

//! A revolution starting at `start_time` while the robot follows `truth`.
inline localizer::Revolution synthetic_revolution(const core::OccupancyGrid& grid,
                                                  const Trajectory& truth, double start_time,
                                                  const ScanOptions& options, std::mt19937& rng) {
  localizer::Revolution rev;
  rev.start_time = start_time;
  std::normal_distribution<double> noise(0.0, options.noise);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const core::Pose2 mount{options.scanner.x, options.scanner.y, options.scanner.yaw};
  for (int i = 0; i < localizer::kReadingsPerRevolution; ++i) {
    const core::Pose2 scanner = localizer::compose(truth(rev.reading_time(i)), mount);
    const double angle = scanner.phi + localizer::Revolution::angle(i);
    std::optional<double> range =
        core::cast_ray(grid, scanner.position(), angle, localizer::kMaxRange);
    if (options.other_robot) {
      const auto body = core::cast_ray_to_circle(scanner.position(), angle, *options.other_robot,
                                                 options.other_radius);
      if (body && (!range || *body < *range)) range = body;
    }
    double r = range ? *range + noise(rng) : 0.0;
    if (range && unit(rng) < options.outliers)
      r = localizer::kMinRange + unit(rng) * (*range - localizer::kMinRange);
    rev.readings[static_cast<std::size_t>(i)].range = localizer::Revolution::valid(r) ? r : 0.0;
  }
  return rev;
}

//! The odometry of `truth` at 100 Hz over [from, to], in an odometry frame that is the map
//! frame moved by `drift` (the bridge's frame starts wherever the robot was switched on).
inline localizer::OdometryHistory odometry_of(const Trajectory& truth, double from, double to,
                                              const core::Pose2& drift = {2.0, -1.0, 0.7}) {
  localizer::OdometryHistory history(4.0, 0.05);
  for (double t = from; t <= to + 1e-9; t += 0.01)
    history.add({t, localizer::between(drift, truth(t))});
  return history;
}

inline Trajectory standing(const core::Pose2& pose) {
  return [pose](double) { return pose; };
}

//! Random poses whose position is at least `clearance` from every obstacle and the border.
inline std::vector<core::Pose2> free_poses(const core::DistanceField& field, int count,
                                           double clearance, std::mt19937& rng) {
  const core::OccupancyGrid& grid = field.grid();
  std::uniform_real_distribution<double> ux(grid.origin().x(),
                                            grid.origin().x() + grid.size_m().x());
  std::uniform_real_distribution<double> uy(grid.origin().y(),
                                            grid.origin().y() + grid.size_m().y());
  std::uniform_real_distribution<double> uphi(-std::numbers::pi, std::numbers::pi);
  std::vector<core::Pose2> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 100000; ++tries) {
    const core::Vec2 p(ux(rng), uy(rng));
    if (field.distance(p) >= clearance) out.push_back({p.x(), p.y(), uphi(rng)});
  }
  return out;
}

//! `pose` moved by `distance` in a random direction and turned by +-`turn`.
inline core::Pose2 offset(const core::Pose2& pose, double distance, double turn,
                          std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  const double direction = u(rng);
  const double sign = u(rng) < 0 ? -1.0 : 1.0;
  return {pose.x + distance * std::cos(direction), pose.y + distance * std::sin(direction),
          core::wrap_angle(pose.phi + sign * turn)};
}

inline double position_error(const core::Pose2& a, const core::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}
inline double heading_error(const core::Pose2& a, const core::Pose2& b) {
  return std::abs(core::wrap_angle(a.phi - b.phi));
}

}  // namespace duo::test
