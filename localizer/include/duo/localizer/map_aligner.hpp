#pragma once
// The localiser's aligner on the real map: a revolution undistorted by the odometry
// (scan_points), the readings on the other robot dropped, then the scan matcher, or the coarse
// search and the matcher.

#include <memory>

#include "duo/common/robot_description.hpp"
#include "duo/core/distance_field.hpp"
#include "duo/localizer/coarse_search.hpp"
#include "duo/localizer/matcher_config.hpp"
#include "duo/localizer/scan_aligner.hpp"
#include "duo/localizer/scan_matcher.hpp"

namespace duo::localizer {

class MapAligner : public ScanAligner {
 public:
  //! Keeps `field`, which must outlive it. From `robot`: the scanner's mount and the radius
  //! the other robot is seen with. Throws config::ConfigError for a bad config.
  MapAligner(const core::DistanceField& field, const MatcherConfig& config,
             const RobotDescription& robot);

  ScanMatch align(const Revolution& revolution, const OdometryHistory& odometry,
                  const core::Pose2& guess, const std::optional<OtherRobot>& other) override;
  ScanMatch search(const Revolution& revolution, const OdometryHistory& odometry,
                   const core::Pose2& centre, const std::optional<OtherRobot>& other) override;

 private:
  ScanPoints points(const Revolution& revolution, const OdometryHistory& odometry,
                    const core::Pose2& guess, const std::optional<OtherRobot>& other) const;

  ScanMatcher matcher_;
  CoarseSearch coarse_;
  MountPose scanner_;
  double other_radius_;
};

}  // namespace duo::localizer
