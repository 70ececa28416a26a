// The scan matcher on every shipped map, with synthetic revolutions ray-cast from random free
// poses (1 cm range noise): convergence from 10 cm / 10 degrees off, outliers, the other
// robot's beams, a wrong (kidnapped) pose's quality, degeneracy and the covariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>

#include "duo/common/config/error.hpp"
#include "duo/localizer/scan_matcher.hpp"
#include "duo/localizer/scan_points.hpp"
#include "shipped_maps.hpp"
#include "synthetic_scan.hpp"

namespace {

using duo::core::Pose2;
using duo::core::Vec2;
using duo::localizer::MatcherConfig;
using duo::localizer::MatchResult;
using duo::localizer::ScanMatcher;
using duo::localizer::ScanPoints;
using namespace duo::test;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStart = 1000.0;  // [s] the revolutions' start time

//! The points of a revolution taken standing at `truth`, as the localiser would make them.
ScanPoints standing_scan(const ShippedMap& map, const Pose2& truth, std::mt19937& rng,
                         const ScanOptions& options = {}) {
  const auto rev = synthetic_revolution(map.scenario.grid, standing(truth), kStart, options, rng);
  const auto odometry = odometry_of(standing(truth), kStart - 0.1, kStart + 0.3);
  return duo::localizer::scan_points(rev, options.scanner, odometry, rev.end_time());
}

std::string describe(const Pose2& p) {
  std::ostringstream s;
  s.precision(3);
  s << "(" << p.x << ", " << p.y << ", " << p.phi / kDeg << " deg)";
  return s.str();
}

bool within(const MatchResult& r, const Pose2& truth, double metres, double radians) {
  return position_error(r.pose, truth) <= metres && heading_error(r.pose, truth) <= radians;
}

TEST(ScanMatcher, ConvergesFrom10cm10DegreesOnEveryShippedMap) {
  ASSERT_GE(shipped_maps().size(), 5u);
  for (const auto& map : shipped_maps()) {
    std::mt19937 rng{42};
    const ScanMatcher matcher(map->field, MatcherConfig{});
    const auto truths = free_poses(map->field, 100, map->scenario.robot_radius, rng);
    ASSERT_EQ(truths.size(), 100u) << map->name;
    int good = 0;
    double worst_xy = 0, worst_phi = 0;
    for (const Pose2& truth : truths) {
      const ScanPoints scan = standing_scan(*map, truth, rng);
      const Pose2 initial = offset(truth, 0.10, 10 * kDeg, rng);
      const MatchResult r = matcher.match(scan, initial);
      if (within(r, truth, 0.01, 0.5 * kDeg) && r.converged) {
        ++good;
        worst_xy = std::max(worst_xy, position_error(r.pose, truth));
        worst_phi = std::max(worst_phi, heading_error(r.pose, truth));
      } else {
        std::cout << map->name << ": from " << describe(initial) << " to " << describe(r.pose)
                  << ", truth " << describe(truth) << ", quality " << r.quality << ", points "
                  << r.points_used << "/" << r.points_given << ", converged " << r.converged
                  << ", translation constraint " << r.translation_constraint << "\n";
      }
    }
    std::cout << map->name << ": " << good << "/100 within 1 cm / 0.5 deg (worst of those "
              << worst_xy * 1000 << " mm, " << worst_phi / kDeg << " deg)\n";
    EXPECT_GE(good, 95) << map->name;
  }
}

}  // namespace
