#pragma once
// One robot's localisation, without DDS or a serial port: wheel odometry in, revolutions in,
// the map pose out, and the state that says whether to trust it.
//
//   waiting       no start pose, no odometry or no revolution yet: nothing published
//   initializing  a coarse search around the start pose, on each revolution, until one
//                 reaches start_quality: then tracking
//   tracking      each revolution matched from the filter's prediction and fused; the pose
//                 is published at every odometry sample
//   lost          matches rejected for lost_after seconds, no revolution for that long (a
//                 silent scanner: check_silence), or a good match that jumps where
//                 the odometry cannot have gone: the pose stops (the controllers stop on its
//                 absence); each revolution is searched around the last estimate (moved on by
//                 the odometry) and around the jump's match, and tracking resumes after
//                 relocalise_scans consecutive good matches that agree with the odometry
//
// Thread-safe: odometry, the other robot's pose and queries may come from other threads than
// the revolutions; a revolution's matching runs without the lock held.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "duo/common/enum_table.hpp"
#include "duo/localizer/localizer_config.hpp"
#include "duo/localizer/odometry_history.hpp"
#include "duo/localizer/pose_filter.hpp"
#include "duo/localizer/scan_aligner.hpp"

namespace duo::localizer {

enum class LocalizationState { kWaiting, kInitializing, kTracking, kLost };
constexpr auto enum_table(LocalizationState) {
  using enum LocalizationState;
  return std::array{std::pair{kWaiting, "waiting"}, std::pair{kInitializing, "initializing"},
                    std::pair{kTracking, "tracking"}, std::pair{kLost, "lost"}};
}
static_assert(enum_table_complete(enum_table(LocalizationState{}), LocalizationState::kLost));
const char* to_string(LocalizationState state);

struct LocalizationStatus {
  LocalizationState state{LocalizationState::kWaiting};
  std::string reason;         // why not tracking; empty while tracking
  double match_quality{0.0};  // of the last revolution's match
  int beams_used{0};          // of the last revolution's match
  std::uint64_t scans{0};     // revolutions processed
  std::uint64_t scans_rejected{0};
  std::uint64_t relocalisations{0};
};

//! What one revolution did (for the log and the status).
struct ScanOutcome {
  LocalizationState state{LocalizationState::kWaiting};
  bool fused{false};
  bool state_changed{false};
  std::string message;  // the change of state, for the log; empty when none
};

class Localization {
 public:
  //! Throws config::ConfigError for a config that breaks its rules.
  Localization(LocalizerConfig config, std::unique_ptr<ScanAligner> aligner);

  //! The pose to start from (the scenario's or the plan's start). A new start while not
  //! tracking restarts the initialisation from it; while tracking it is ignored.
  void set_start(const core::Pose2& start);
  void add_odometry(const TimedPose& odom);
  //! The other robot's map pose (its own localiser's), to drop the readings that fall on it.
  void set_other_robot(const TimedPose& pose);

  //! Matches one revolution and moves the state on. Called from one thread at a time.
  ScanOutcome process(const Revolution& revolution);

  //! The map pose at the instant of odometry sample `odom` while tracking, and while that
  //! instant is within lost_after of the last fused revolution's end; nullopt otherwise.
  std::optional<PoseEstimate> pose_for(const TimedPose& odom) const;
  //! While tracking, no revolution at all within lost_after before `time` (the host clock):
  //! lost, as on rejected matches. The program calls it on its status ticks, since a scanner
  //! that went silent brings no revolution to process(); pose_for already gives nothing then.
  ScanOutcome check_silence(double time);
  LocalizationStatus status() const;
  const LocalizerConfig& config() const { return config_; }

 private:
  struct Candidate {
    core::Pose2 pose;
    TimedPose odom;
    int count{0};
  };
  ScanOutcome change_state(LocalizationState next, std::string reason, std::string message);
  ScanOutcome initialise(const Revolution& rev, const OdometryHistory& odometry,
                         const TimedPose& odom_at_end, const std::optional<OtherRobot>& other,
                         const core::Pose2& start);
  ScanOutcome track(const Revolution& rev, const OdometryHistory& odometry,
                    const TimedPose& odom_at_end, const std::optional<OtherRobot>& other);
  ScanOutcome relocalise(const Revolution& rev, const OdometryHistory& odometry,
                         const TimedPose& odom_at_end, const std::optional<OtherRobot>& other);
  bool good(const ScanMatch& m, double threshold) const;
  //! The filter started afresh at match `m` (the lock held): the start, a relocalisation.
  void restart_filter(const ScanMatch& m, const TimedPose& odom_at_end);
  //! Into tracking with `message` for the log, the revolution fused.
  ScanOutcome now_tracking(std::string message);
  //! The last match into the status (the lock held); a match not `accepted` counts rejected.
  void record(const ScanMatch& m, bool accepted);
  std::optional<OtherRobot> other_robot_at(double time) const;

  LocalizerConfig config_;
  std::unique_ptr<ScanAligner> aligner_;
  mutable std::mutex mutex_;
  OdometryHistory odometry_;
  PoseFilter filter_;
  std::optional<core::Pose2> start_;
  std::optional<TimedPose> other_;
  LocalizationStatus status_;
  double last_revolution_end_{0.0};     // [s] end of the last revolution processed
  double last_good_time_{0.0};          // [s] end of the last fused revolution
  std::optional<Candidate> candidate_;  // while lost: where the matches say the robot is
};

}  // namespace duo::localizer
