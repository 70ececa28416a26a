#pragma once
// How the localiser asks for a revolution to be placed on the map, without knowing how it is
// done: the real one undistorts the readings with the odometry and runs the scan matcher
// (map_aligner.hpp); the localiser's tests put a scripted one in its place.

#include <Eigen/Core>
#include <optional>

#include "duo/core/geometry.hpp"
#include "duo/localizer/odometry_history.hpp"
#include "duo/localizer/revolution.hpp"

namespace duo::localizer {

//! Where a revolution puts the robot, at the revolution's end_time().
struct ScanMatch {
  core::Pose2 pose;
  Eigen::Matrix3d covariance{Eigen::Matrix3d::Identity()};
  double quality{0.0};  // 0..1: the fraction of the used readings that lie on the map
  int beams_used{0};
  //! The fraction of the readings that land well inside obstacles or off the map: a wrong
  //! pose's sign (the beams of a right one end on walls, not through them).
  double behind_walls{0.0};
  bool converged{false};
};

//! What the aligner knows of the other robot: its map position, to drop the readings on it.
struct OtherRobot {
  core::Vec2 position{core::Vec2::Zero()};
};

class ScanAligner {
 public:
  virtual ~ScanAligner() = default;
  //! A local match from `guess` (the robot's map pose at the revolution's end).
  virtual ScanMatch align(const Revolution& revolution, const OdometryHistory& odometry,
                          const core::Pose2& guess, const std::optional<OtherRobot>& other) = 0;
  //! A search of the configured window around `centre`, then a local match from its best.
  virtual ScanMatch search(const Revolution& revolution, const OdometryHistory& odometry,
                           const core::Pose2& centre, const std::optional<OtherRobot>& other) = 0;
};

}  // namespace duo::localizer
