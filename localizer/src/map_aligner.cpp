#include "duo/localizer/map_aligner.hpp"

namespace duo::localizer {

namespace {

ScanMatch to_scan_match(const MatchResult& r) {
  ScanMatch m;
  m.pose = r.pose;
  m.covariance = r.covariance;
  m.quality = r.quality;
  m.beams_used = r.points_used;
  m.behind_walls = r.behind_walls;
  m.converged = r.converged;
  return m;
}

}  // namespace

MapAligner::MapAligner(const core::DistanceField& field, const MatcherConfig& config,
                       const RobotDescription& robot)
    : matcher_(field, config),
      coarse_(matcher_),
      scanner_(robot.scanner),
      other_radius_(robot.radius) {}

ScanPoints MapAligner::points(const Revolution& revolution, const OdometryHistory& odometry,
                              const core::Pose2& guess,
                              const std::optional<OtherRobot>& other) const {
  ScanPoints p =
      scan_points(revolution, scanner_, odometry, revolution.end_time(), matcher_.config().scan);
  if (other) {
    // The other robot as the notes see it: a cylinder of the robot's radius.
    drop_points_near(p, guess, other->position, other_radius_,
                     matcher_.config().scan.other_robot_margin);
  }
  return p;
}

ScanMatch MapAligner::align(const Revolution& revolution, const OdometryHistory& odometry,
                            const core::Pose2& guess, const std::optional<OtherRobot>& other) {
  return to_scan_match(matcher_.match(points(revolution, odometry, guess, other), guess));
}

ScanMatch MapAligner::search(const Revolution& revolution, const OdometryHistory& odometry,
                             const core::Pose2& centre, const std::optional<OtherRobot>& other) {
  return to_scan_match(coarse_.search(points(revolution, odometry, centre, other), centre));
}

}  // namespace duo::localizer
