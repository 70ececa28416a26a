#include "localizer_messages.hpp"

#include <cmath>
#include <numbers>

#include "duo/services/planar_orientation.hpp"
#include "duo/services/time.hpp"

namespace duo::localizer::app {

namespace {

void set_pose(geometry_msgs::msg::Pose& out, const core::Pose2& p) {
  out.position().x(p.x);
  out.position().y(p.y);
  out.position().z(0.0);
  out.orientation() = services::orientation_of_yaw(p.phi);
}

constexpr double kUnestimatedVariance = 1e6;  // z, roll, pitch

}  // namespace

TimedPose to_timed_pose(const geometry_msgs::msg::PoseStamped& m) {
  return {
      services::to_seconds(m.header().stamp()),
      {m.pose().position().x(), m.pose().position().y(), services::yaw_of(m.pose().orientation())}};
}

TimedPose to_timed_pose(const nav_msgs::msg::Odometry& m) {
  const auto& p = m.pose().pose();
  return {services::to_seconds(m.header().stamp()),
          {p.position().x(), p.position().y(), services::yaw_of(p.orientation())}};
}

sensor_msgs::msg::LaserScan to_scan_message(const Revolution& rev, const std::string& frame_id) {
  sensor_msgs::msg::LaserScan m;
  m.header().stamp() = services::stamp_from_seconds(rev.start_time);
  m.header().frame_id(frame_id);
  constexpr double kStep = std::numbers::pi / 180.0;
  m.angle_min(0.0f);
  m.angle_max(static_cast<float>(Revolution::angle(kReadingsPerRevolution - 1)));
  m.angle_increment(static_cast<float>(-kStep));
  m.time_increment(static_cast<float>(rev.period / kReadingsPerRevolution));
  m.scan_time(static_cast<float>(rev.period));
  m.range_min(static_cast<float>(kMinRange));
  m.range_max(static_cast<float>(kMaxRange));
  m.ranges().reserve(kReadingsPerRevolution);
  m.intensities().reserve(kReadingsPerRevolution);
  for (const Reading& r : rev.readings) {
    m.ranges().push_back(static_cast<float>(r.range));
    m.intensities().push_back(static_cast<float>(r.intensity));
  }
  return m;
}

geometry_msgs::msg::PoseStamped to_pose_message(const PoseEstimate& e, double stamp) {
  geometry_msgs::msg::PoseStamped m;
  m.header().stamp() = services::stamp_from_seconds(stamp);
  m.header().frame_id("map");
  set_pose(m.pose(), e.pose);
  return m;
}

geometry_msgs::msg::PoseWithCovarianceStamped to_pose_with_covariance_message(const PoseEstimate& e,
                                                                              double stamp) {
  geometry_msgs::msg::PoseWithCovarianceStamped m;
  m.header().stamp() = services::stamp_from_seconds(stamp);
  m.header().frame_id("map");
  set_pose(m.pose().pose(), e.pose);
  auto& c = m.pose().covariance();
  c.fill(0.0);
  constexpr int kRos[3] = {0, 1, 5};  // x, y, yaw among (x, y, z, roll, pitch, yaw)
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c[kRos[i] * 6 + kRos[j]] = e.covariance(i, j);
  }
  for (int k : {2, 3, 4}) c[k * 6 + k] = kUnestimatedVariance;
  return m;
}

duo_msgs::msg::LocalizerStatus to_status_message(const LocalizationStatus& s,
                                                 const StatusExtras& extras) {
  duo_msgs::msg::LocalizerStatus m;
  m.stamp() = services::now_stamp();
  m.robot(extras.robot);
  m.state(to_string(s.state));
  m.reason(s.reason);
  m.port(extras.port);
  m.match_quality(s.match_quality);
  m.beams_used(static_cast<std::uint32_t>(s.beams_used));
  m.scans(s.scans);
  m.scans_rejected(s.scans_rejected);
  m.relocalisations(s.relocalisations);
  m.decode_errors(extras.decode_errors);
  m.reconnects(extras.reconnects);
  m.scan_rate_hz(extras.scan_rate_hz);
  m.latency_ms(extras.latency_ms);
  return m;
}

}  // namespace duo::localizer::app
