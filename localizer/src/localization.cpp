#include "duo/localizer/localization.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "duo/common/config.hpp"

namespace duo::localizer {

using core::Pose2;

const char* to_string(LocalizationState state) { return enum_name(state, "unknown"); }

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

int usable_readings(const Revolution& rev) {
  int n = 0;
  for (const Reading& r : rev.readings) n += Revolution::valid(r.range) ? 1 : 0;
  return n;
}

ScanOutcome unchanged(LocalizationState state) {
  ScanOutcome out;
  out.state = state;
  return out;
}

std::string describe_pose(const Pose2& p) {
  return fmt::format("({:.3f}, {:.3f}, {:.1f} deg)", p.x, p.y, p.phi * kDegrees);
}

//! A start's covariance: what the coarse search resolves, about its grid's step.
Eigen::Matrix3d start_covariance() {
  return Eigen::Vector3d(0.02 * 0.02, 0.02 * 0.02, 0.02 * 0.02).asDiagonal();
}

}  // namespace

Localization::Localization(LocalizerConfig config, std::unique_ptr<ScanAligner> aligner)
    : config_(std::move(config)), aligner_(std::move(aligner)), filter_(config_.filter) {
  config::validate(config_, "localizer", "");
  status_.reason = "no revolution yet";
}

void Localization::set_start(const Pose2& start) {
  std::lock_guard lock(mutex_);
  start_ = start;
}

void Localization::add_odometry(const TimedPose& odom) {
  std::lock_guard lock(mutex_);
  odometry_.add(odom);
}

void Localization::set_other_robot(const TimedPose& pose) {
  std::lock_guard lock(mutex_);
  other_ = pose;
}

std::optional<OtherRobot> Localization::other_robot_at(double time) const {
  if (!other_ || std::abs(time - other_->time) > config_.tracking.other_robot_timeout) {
    return std::nullopt;
  }
  return OtherRobot{other_->pose.position()};
}

void Localization::restart_filter(const ScanMatch& m, const TimedPose& odom_at_end) {
  filter_.reset(m.pose, start_covariance(), odom_at_end);
  last_good_time_ = odom_at_end.time;  // the revolution's end
}

ScanOutcome Localization::now_tracking(std::string message) {
  ScanOutcome out = change_state(LocalizationState::kTracking, "", std::move(message));
  out.fused = true;
  return out;
}

void Localization::record(const ScanMatch& m, bool accepted) {
  status_.match_quality = m.quality;
  status_.beams_used = m.beams_used;
  if (!accepted) ++status_.scans_rejected;
}

bool Localization::good(const ScanMatch& m, double threshold) const {
  return m.converged && m.quality >= threshold && m.beams_used >= config_.tracking.min_beams &&
         m.behind_walls <= config_.tracking.max_behind_walls;
}

ScanOutcome Localization::change_state(LocalizationState next, std::string reason,
                                       std::string message) {
  std::lock_guard lock(mutex_);
  ScanOutcome out;
  out.state_changed = next != status_.state;
  out.state = next;
  status_.state = next;
  status_.reason = std::move(reason);
  if (out.state_changed) out.message = std::move(message);
  return out;
}

ScanOutcome Localization::process(const Revolution& rev) {
  OdometryHistory odometry;
  std::optional<Pose2> start;
  std::optional<OtherRobot> other;
  LocalizationState state;
  {
    std::lock_guard lock(mutex_);
    ++status_.scans;
    last_revolution_end_ = rev.end_time();
    odometry = odometry_;
    start = start_;
    other = other_robot_at(rev.end_time());
    state = status_.state;
  }
  const auto odom_pose = odometry.at(rev.end_time());
  const int usable = usable_readings(rev);
  std::string rejection;
  if (!odom_pose) {
    rejection = odometry.empty() ? "no wheel odometry yet"
                                 : "the wheel odometry does not cover the revolution";
  } else if (usable < config_.tracking.min_beams) {
    rejection = fmt::format("only {} usable readings in the revolution (at least {})", usable,
                            config_.tracking.min_beams);
  }
  if (!rejection.empty()) {
    {
      std::lock_guard lock(mutex_);
      ++status_.scans_rejected;
    }
    if (state == LocalizationState::kTracking) {
      if (rev.end_time() - last_good_time_ < config_.tracking.lost_after) return unchanged(state);
      return change_state(
          LocalizationState::kLost, rejection,
          fmt::format("lost: {} for {:.1f} s", rejection, rev.end_time() - last_good_time_));
    }
    if (state == LocalizationState::kLost) return change_state(state, rejection, "");
    return change_state(LocalizationState::kWaiting, rejection, "waiting: " + rejection);
  }
  const TimedPose odom_at_end{rev.end_time(), *odom_pose};
  switch (state) {
    case LocalizationState::kWaiting:
    case LocalizationState::kInitializing:
      if (!start) {
        return change_state(LocalizationState::kWaiting,
                            "no start pose yet (the scenario's or the plan's)", "");
      }
      return initialise(rev, odometry, odom_at_end, other, *start);
    case LocalizationState::kTracking:
      return track(rev, odometry, odom_at_end, other);
    case LocalizationState::kLost:
      return relocalise(rev, odometry, odom_at_end, other);
  }
  return unchanged(state);
}

ScanOutcome Localization::initialise(const Revolution& rev, const OdometryHistory& odometry,
                                     const TimedPose& odom_at_end,
                                     const std::optional<OtherRobot>& other, const Pose2& start) {
  const ScanMatch m = aligner_->search(rev, odometry, start, other);
  const bool found = good(m, config_.tracking.start_quality);
  {
    std::lock_guard lock(mutex_);
    record(m, found);
  }
  if (!found) {
    return change_state(
        LocalizationState::kInitializing,
        fmt::format("no match around the start pose {} (best quality {:.2f}, needs {:.2f})",
                    describe_pose(start), m.quality, config_.tracking.start_quality),
        fmt::format("initializing: searching around the start pose {}", describe_pose(start)));
  }
  {
    std::lock_guard lock(mutex_);
    restart_filter(m, odom_at_end);
  }
  return now_tracking(
      fmt::format("tracking: localised at {} (quality {:.2f}, {} readings), {:.3f} m and "
                  "{:.1f} deg from the start pose",
                  describe_pose(m.pose), m.quality, m.beams_used,
                  std::hypot(m.pose.x - start.x, m.pose.y - start.y),
                  core::wrap_angle(m.pose.phi - start.phi) * kDegrees));
}

ScanOutcome Localization::track(const Revolution& rev, const OdometryHistory& odometry,
                                const TimedPose& odom_at_end,
                                const std::optional<OtherRobot>& other) {
  Pose2 prior;
  {
    std::lock_guard lock(mutex_);
    prior = filter_.predict(odom_at_end, false).pose;
  }
  const ScanMatch m = aligner_->align(rev, odometry, prior, other);
  std::unique_lock lock(mutex_);
  const bool matched = good(m, config_.tracking.min_quality);
  record(m, matched);
  if (!matched) {
    const double bad_for = rev.end_time() - last_good_time_;
    if (bad_for < config_.tracking.lost_after) return unchanged(LocalizationState::kTracking);
    lock.unlock();
    return change_state(
        LocalizationState::kLost,
        fmt::format("match quality under {:.2f} for {:.1f} s (last {:.2f}, {} readings)",
                    config_.tracking.min_quality, bad_for, m.quality, m.beams_used),
        fmt::format("lost: the scan matches have been under quality {:.2f} for {:.1f} s (last "
                    "{:.2f}); the pose stops",
                    config_.tracking.min_quality, bad_for, m.quality));
  }
  const FilterUpdate check = filter_.innovation(m.pose, m.covariance, odom_at_end);
  const double jump = std::hypot(check.innovation.x(), check.innovation.y());
  const double heading_jump = std::abs(check.innovation.z());
  if (jump > config_.tracking.max_jump || heading_jump > config_.tracking.max_heading_jump) {
    ++status_.scans_rejected;
    candidate_ = Candidate{m.pose, odom_at_end, 1};  // where the scan says it is: a lead
    lock.unlock();
    const std::string what = fmt::format(
        "a good match (quality {:.2f}) {:.3f} m and {:.1f} deg from where the "
        "odometry puts the robot",
        m.quality, jump, check.innovation.z() * kDegrees);
    return change_state(LocalizationState::kLost, what,
                        "lost: " + what +
                            " (moved by hand, or the wheels slipped); the pose "
                            "stops");
  }
  // Poses up to the newest odometry sample are out already: the correction blends in from it.
  const double published_up_to = odometry_.newest() ? odometry_.newest()->time : odom_at_end.time;
  filter_.update(m.pose, m.covariance, odom_at_end, published_up_to);
  last_good_time_ = rev.end_time();
  ScanOutcome out = unchanged(LocalizationState::kTracking);
  out.fused = true;
  return out;
}

ScanOutcome Localization::relocalise(const Revolution& rev, const OdometryHistory& odometry,
                                     const TimedPose& odom_at_end,
                                     const std::optional<OtherRobot>& other) {
  Pose2 prior;
  std::optional<Candidate> candidate;
  {
    std::lock_guard lock(mutex_);
    prior = filter_.predict(odom_at_end, false).pose;
    candidate = candidate_;
  }
  // Follow the candidate, when there is one, by a local match from where the odometry has
  // taken it since; else (or when that fails) search around the last estimate.
  std::optional<Pose2> moved;
  ScanMatch m;
  if (candidate) {
    moved = compose(candidate->pose, between(candidate->odom.pose, odom_at_end.pose));
    m = aligner_->align(rev, odometry, *moved, other);
  }
  const bool followed = candidate && good(m, config_.tracking.min_quality);
  if (!followed) m = aligner_->search(rev, odometry, prior, other);
  const bool found = followed || good(m, config_.tracking.start_quality);

  std::unique_lock lock(mutex_);
  record(m, found);
  if (!found) {
    candidate_.reset();
    return unchanged(LocalizationState::kLost);
  }
  const bool agrees =
      followed &&
      std::hypot(m.pose.x - moved->x, m.pose.y - moved->y) <=
          config_.tracking.consistent_position &&
      std::abs(core::wrap_angle(m.pose.phi - moved->phi)) <= config_.tracking.consistent_heading;
  const int count = agrees ? candidate->count + 1 : 1;
  candidate_ = Candidate{m.pose, odom_at_end, count};
  if (count < config_.tracking.relocalise_scans) return unchanged(LocalizationState::kLost);
  restart_filter(m, odom_at_end);
  candidate_.reset();
  ++status_.relocalisations;
  lock.unlock();
  return now_tracking(
      fmt::format("tracking again: relocalised at {} (quality {:.2f}) after {} agreeing matches",
                  describe_pose(m.pose), m.quality, count));
}

ScanOutcome Localization::check_silence(double time) {
  double silent_for = 0;
  {
    std::lock_guard lock(mutex_);
    // Revolutions that come but match poorly are process()'s to judge, with their own reason.
    silent_for = time - last_revolution_end_;
    if (status_.state != LocalizationState::kTracking ||
        silent_for <= config_.tracking.lost_after) {
      return unchanged(status_.state);
    }
  }
  const std::string why =
      fmt::format("no revolution for {:.1f} s (is the scanner streaming?)", silent_for);
  return change_state(LocalizationState::kLost, why, "lost: " + why + "; the pose stops");
}

std::optional<PoseEstimate> Localization::pose_for(const TimedPose& odom) const {
  std::lock_guard lock(mutex_);
  if (status_.state != LocalizationState::kTracking) return std::nullopt;
  if (odom.time - last_good_time_ > config_.tracking.lost_after) return std::nullopt;
  return filter_.predict(odom, true);
}

LocalizationStatus Localization::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace duo::localizer
