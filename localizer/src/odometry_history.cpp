#include "duo/localizer/odometry_history.hpp"

#include <algorithm>
#include <cmath>

namespace duo::localizer {

using core::Pose2;
using core::Vec2;
using core::wrap_angle;

Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.phi), s = std::sin(a.phi);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.phi + b.phi)};
}

Pose2 between(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.phi), s = std::sin(a.phi);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(b.phi - a.phi)};
}

Vec2 transform(const Pose2& pose, const Vec2& point) {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  return {pose.x + c * point.x() - s * point.y(), pose.y + s * point.x() + c * point.y()};
}

OdometryHistory::OdometryHistory(double span, double max_extrapolation)
    : span_(span), max_extrapolation_(max_extrapolation) {}

void OdometryHistory::add(const TimedPose& sample) {
  if (!samples_.empty()) {
    const double newest = samples_.back().time;
    if (sample.time <= newest) return;
    if (sample.time - newest > span_) samples_.clear();
  }
  samples_.push_back(sample);
  while (samples_.size() > 2 && samples_.front().time < sample.time - span_) samples_.pop_front();
}

namespace {

Pose2 interpolate(const TimedPose& a, const TimedPose& b, double time) {
  return core::interpolate(a.pose, b.pose, (time - a.time) / (b.time - a.time));
}

}  // namespace

std::optional<Pose2> OdometryHistory::at(double time) const {
  if (samples_.empty() || time < samples_.front().time) return std::nullopt;
  const TimedPose& last = samples_.back();
  if (time >= last.time) {
    if (time - last.time > max_extrapolation_) return std::nullopt;
    if (samples_.size() < 2) return last.pose;
    return interpolate(samples_[samples_.size() - 2], last, time);  // u > 1: extrapolates
  }
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), time,
                                      [](double t, const TimedPose& s) { return t < s.time; });
  return interpolate(*(after - 1), *after, time);
}

std::optional<TimedPose> OdometryHistory::newest() const {
  if (samples_.empty()) return std::nullopt;
  return samples_.back();
}

std::optional<double> OdometryHistory::oldest_time() const {
  if (samples_.empty()) return std::nullopt;
  return samples_.front().time;
}

}  // namespace duo::localizer
