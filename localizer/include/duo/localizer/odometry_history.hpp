#pragma once
// The last seconds of wheel odometry, to ask where the robot was at any instant of them: the
// undistortion of a revolution (each reading at its own instant) and the pose at a scan's
// time both need it. Poses are in the bridge's odometry frame, which drifts; only motion
// between two instants of it is used.

#include <deque>
#include <optional>

#include "duo/core/geometry.hpp"

namespace duo::localizer {

//! a * b: the pose b, given in the frame of a, in a's parent frame.
core::Pose2 compose(const core::Pose2& a, const core::Pose2& b);
//! a^-1 * b: the pose b seen from a.
core::Pose2 between(const core::Pose2& a, const core::Pose2& b);
//! A point given in the frame of `pose`, in its parent frame.
core::Vec2 transform(const core::Pose2& pose, const core::Vec2& point);

struct TimedPose {
  double time{0.0};  // [s] since the epoch, the bridge's stamp
  core::Pose2 pose;
};

class OdometryHistory {
 public:
  //! Keeps `span` seconds; extrapolates at most `max_extrapolation` beyond the newest sample.
  explicit OdometryHistory(double span = 2.0, double max_extrapolation = 0.05);

  //! A sample older than the newest is dropped (DDS best effort may reorder); one more than
  //! `span` newer than the newest starts the history again (a bridge that restarted).
  void add(const TimedPose& sample);
  //! The pose at `time`: interpolated between the samples around it (the heading along the
  //! shorter way), or extrapolated at the newest sample's velocity up to max_extrapolation;
  //! nullopt before the oldest sample, too far beyond the newest, or with no samples.
  std::optional<core::Pose2> at(double time) const;
  std::optional<TimedPose> newest() const;
  std::optional<double> oldest_time() const;
  bool empty() const { return samples_.empty(); }
  void clear() { samples_.clear(); }

 private:
  double span_;
  double max_extrapolation_;
  std::deque<TimedPose> samples_;
};

}  // namespace duo::localizer
