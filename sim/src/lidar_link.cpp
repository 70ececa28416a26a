#include "duo/sim/lidar_link.hpp"

#include <algorithm>
#include <cmath>

#include "duo/core/raycast.hpp"

namespace duo::sim {

using localizer::kMaxRange;
using localizer::kReadingsPerRevolution;
using localizer::Reading;
using localizer::Revolution;

namespace {

// Each robot its own stream: the two scanners' noise must not be the same numbers.
std::uint64_t stream_seed(std::uint32_t seed, Side side) {
  return (static_cast<std::uint64_t>(seed) << 1) | static_cast<std::uint64_t>(index(side));
}

}  // namespace

LidarLink::LidarLink(Side side, core::OccupancyGrid map, const LidarLinkOptions& options)
    : side_(side),
      map_(std::move(map)),
      options_(options),
      rng_(stream_seed(options.params.seed, side)),
      noise_(0.0, 1.0) {
  config::validate(options_.params, "sim config", "lidar");
  localizer::EmulatedLds01Options lds;
  lds.link = options_.link;
  lds.rpm = options_.params.rpm;
  scanner_ = std::make_unique<localizer::EmulatedLds01>(std::move(lds));
}

double LidarLink::next_time() const {
  return static_cast<double>(taken_) * period() / kReadingsPerRevolution;
}

core::Pose2 LidarLink::scanner_pose(const core::Pose2& self) const {
  const auto& m = options_.mount;
  const double c = std::cos(self.phi);
  const double s = std::sin(self.phi);
  return {self.x + c * m.x - s * m.y, self.y + s * m.x + c * m.y, self.phi + m.yaw};
}

double LidarLink::cast(const core::Pose2& scanner, double angle, const core::Pose2& other,
                       double max_range) const {
  const core::Vec2 from(scanner.x, scanner.y);
  double range = core::cast_ray(map_, from, angle, max_range).value_or(0.0);
  const core::Vec2 centre(other.x + std::cos(other.phi) * options_.other_centre,
                          other.y + std::sin(other.phi) * options_.other_centre);
  if (const auto hit = core::cast_ray_to_circle(from, angle, centre, options_.other_radius)) {
    if (*hit <= max_range && (range == 0.0 || *hit < range)) range = *hit;
  }
  return range;
}

double LidarLink::true_range(int i, const core::Pose2& self, const core::Pose2& other) const {
  const core::Pose2 s = scanner_pose(self);
  const double range = cast(s, s.phi + Revolution::angle(i), other, kMaxRange);
  return Revolution::valid(range) ? range : 0.0;
}

Reading LidarLink::measure(int i, const core::Pose2& self, const core::Pose2& other) {
  const core::Pose2 s = scanner_pose(self);
  // Cast a little beyond the range so that noise can carry a far wall out of it, as it would.
  const double sigma = options_.params.range_noise;
  double range = cast(s, s.phi + Revolution::angle(i), other, kMaxRange + 5 * sigma);
  const bool dropped = options_.params.dropout > 0 && uniform_(rng_) < options_.params.dropout;
  if (range > 0 && sigma > 0) range += sigma * noise_(rng_);
  if (dropped || !Revolution::valid(range)) return Reading{};
  return Reading{range, kIntensity};
}

void LidarLink::step(double time, const core::Pose2& self, const core::Pose2& other) {
  const bool streaming = scanner_->streaming();
  // A tiny tolerance: reading instants fall on step times (1 ms steps, 0.556 ms readings).
  while (next_time() <= time + 1e-12) {
    const int i = next_index();
    scanner_->push(streaming ? measure(i, self, other) : Reading{});
    ++taken_;
  }
}

}  // namespace duo::sim
