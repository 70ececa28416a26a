#include "duo/localizer/scan_points.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace duo::localizer {

using core::Pose2;
using core::Vec2;

std::vector<Vec2> ScanPoints::positions() const {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const ScanPoint& p : points) out.push_back(p.position);
  return out;
}

namespace {

//! The odometry pose at `time`, or at the nearest instant the history covers; `covered` says
//! which. The history covers [oldest sample, newest sample + its extrapolation bound].
Pose2 odometry_at(const OdometryHistory& odometry, double time, bool& covered) {
  if (const std::optional<Pose2> pose = odometry.at(time)) {
    covered = true;
    return *pose;
  }
  covered = false;
  const double oldest = *odometry.oldest_time();
  const double clamped = time < oldest ? oldest : odometry.newest()->time;
  return *odometry.at(clamped);
}

}  // namespace

ScanPoints scan_points(const Revolution& revolution, const MountPose& scanner,
                       const OdometryHistory& odometry, double reference_time,
                       const ScanPointsConfig& config) {
  ScanPoints out;
  out.time = reference_time;
  out.points.reserve(kReadingsPerRevolution / config.decimation + 1);
  const Pose2 mount{scanner.x, scanner.y, scanner.yaw};
  const bool moving = config.undistort && !odometry.empty();
  Pose2 reference;
  if (moving)
    reference = odometry_at(odometry, reference_time, out.reference_covered);
  else
    out.reference_covered = !config.undistort;  // off: nothing to cover; empty: not covered

  for (int i = 0; i < kReadingsPerRevolution; i += config.decimation) {
    const double range = revolution.readings[static_cast<std::size_t>(i)].range;
    if (!Revolution::valid(range)) continue;
    const double a = Revolution::angle(i);
    Vec2 p = transform(mount, Vec2(range * std::cos(a), range * std::sin(a)));
    if (moving) {
      bool covered = true;
      const Pose2 then = odometry_at(odometry, revolution.reading_time(i), covered);
      if (!covered) ++out.uncovered;
      p = transform(between(reference, then), p);
    } else if (config.undistort) {
      ++out.uncovered;
    }
    out.points.push_back({p, i});
  }
  return out;
}

int drop_points_near(ScanPoints& scan, const Pose2& pose_guess, const Vec2& other_centre,
                     double radius, double margin) {
  const double limit = radius + margin;
  const auto on_robot = [&](const ScanPoint& p) {
    return (transform(pose_guess, p.position) - other_centre).squaredNorm() < limit * limit;
  };
  const auto before = scan.points.size();
  std::erase_if(scan.points, on_robot);
  return static_cast<int>(before - scan.points.size());
}

}  // namespace duo::localizer
