// The scan matcher on every shipped map, with synthetic revolutions ray-cast from random free
// poses (1 cm range noise): convergence from 10 cm / 10 degrees off, outliers, the other
// robot's beams, a wrong (kidnapped) pose's quality, degeneracy and the covariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>

#include "duo/common/config/error.hpp"
#include "duo/common/config/fields.hpp"
#include "duo/core/raycast.hpp"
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

struct Spread {
  std::vector<double> values;
  double at(double fraction) {
    std::sort(values.begin(), values.end());
    return values[static_cast<std::size_t>(fraction * (values.size() - 1))];
  }
  std::string line(const char* name) {
    std::ostringstream s;
    s.precision(3);
    s << name << ": min " << at(0) << ", 5% " << at(0.05) << ", median " << at(0.5) << ", 95% "
      << at(0.95) << ", max " << at(1) << " (" << values.size() << ")";
    return s.str();
  }
};

TEST(ScanMatcher, ConvergesFrom10cm10DegreesOnEveryShippedMap) {
  ASSERT_GE(shipped_maps().size(), 5u);
  for (const auto& map : shipped_maps()) {
    std::mt19937 rng{42};
    const ScanMatcher matcher(map->field, MatcherConfig{});
    const auto truths = free_poses(map->field, 100, map->scenario.robot_radius, rng);
    ASSERT_EQ(truths.size(), 100u) << map->name;
    int good = 0;
    double worst_xy = 0, worst_phi = 0;
    Spread constraint;
    for (const Pose2& truth : truths) {
      const ScanPoints scan = standing_scan(*map, truth, rng);
      const Pose2 initial = offset(truth, 0.10, 10 * kDeg, rng);
      const MatchResult r = matcher.match(scan, initial);
      constraint.values.push_back(r.translation_constraint);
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
              << worst_xy * 1000 << " mm, " << worst_phi / kDeg << " deg); translation_"
              << constraint.line("constraint") << "\n";
    EXPECT_GE(good, 95) << map->name;
  }
}

//! The revolution's readings with `fraction` of them replaced by a spurious shorter range
//! (a leg, a cable, dust), the same readings otherwise.
duo::localizer::Revolution with_outliers(duo::localizer::Revolution rev, double fraction,
                                         std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (auto& reading : rev.readings) {
    if (reading.range == 0.0 || unit(rng) >= fraction) continue;
    reading.range =
        duo::localizer::kMinRange + unit(rng) * (reading.range - duo::localizer::kMinRange);
  }
  return rev;
}

TEST(ScanMatcher, TenPercentSpuriousShortRangesMoveTheResultLessThanACentimetre) {
  for (const auto& map : shipped_maps()) {
    std::mt19937 rng{7};
    const ScanMatcher matcher(map->field, MatcherConfig{});
    const auto odometry = odometry_of(standing(Pose2{}), kStart - 0.1, kStart + 0.3);
    for (const Pose2& truth : free_poses(map->field, 20, map->scenario.robot_radius, rng)) {
      const auto clean = synthetic_revolution(map->scenario.grid, standing(truth), kStart, {}, rng);
      const auto dirty = with_outliers(clean, 0.10, rng);
      const duo::MountPose scanner = ScanOptions{}.scanner;
      const auto a = duo::localizer::scan_points(clean, scanner, odometry, clean.end_time());
      const auto b = duo::localizer::scan_points(dirty, scanner, odometry, dirty.end_time());
      const Pose2 initial = offset(truth, 0.10, 10 * kDeg, rng);
      const MatchResult ra = matcher.match(a, initial), rb = matcher.match(b, initial);
      EXPECT_TRUE(rb.converged) << map->name << " " << describe(truth);
      EXPECT_LE(position_error(ra.pose, rb.pose), 0.01) << map->name << " " << describe(truth);
      EXPECT_LE(heading_error(ra.pose, rb.pose), 0.5 * kDeg) << map->name << " " << describe(truth);
      EXPECT_TRUE(within(rb, truth, 0.01, 0.5 * kDeg)) << map->name << " " << describe(truth);
      EXPECT_LT(rb.quality, ra.quality);  // the outliers are not on the map
    }
  }
}

//! A free spot `distance` from `truth` the other robot may stand on (nullopt if none).
std::optional<Vec2> spot_beside(const ShippedMap& map, const Pose2& truth, double distance,
                                std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  for (int tries = 0; tries < 50; ++tries) {
    const double a = u(rng);
    const Vec2 c = truth.position() + distance * Vec2(std::cos(a), std::sin(a));
    if (map.field.distance(c) >= map.scenario.robot_radius) return c;
  }
  return std::nullopt;
}

TEST(ScanMatcher, BeamsOnTheOtherRobotAreDroppedAndTheMatchHolds) {
  for (const auto& map : shipped_maps()) {
    std::mt19937 rng{11};
    const ScanMatcher matcher(map->field, MatcherConfig{});
    int tried = 0;
    for (const Pose2& truth : free_poses(map->field, 20, map->scenario.robot_radius, rng)) {
      const auto other = spot_beside(*map, truth, 0.6, rng);
      if (!other) continue;
      ++tried;
      ScanOptions options;
      options.other_robot = *other;
      const auto rev =
          synthetic_revolution(map->scenario.grid, standing(truth), kStart, options, rng);
      const auto odometry = odometry_of(standing(truth), kStart - 0.1, kStart + 0.3);
      ScanPoints scan = duo::localizer::scan_points(rev, options.scanner, odometry, rev.end_time());
      // The readings the body returned: nearer than the map along the same beam.
      std::vector<int> on_body;
      const Pose2 mount{options.scanner.x, options.scanner.y, options.scanner.yaw};
      const Pose2 sensor = duo::localizer::compose(truth, mount);
      for (const auto& p : scan.points) {
        const double angle = sensor.phi + duo::localizer::Revolution::angle(p.index);
        const auto body = duo::core::cast_ray_to_circle(sensor.position(), angle, *other, 0.21);
        const auto wall = duo::core::cast_ray(map->scenario.grid, sensor.position(), angle, 4.0);
        if (body && (!wall || *body < *wall)) on_body.push_back(p.index);
      }
      // The localiser drops them at its odometry's guess: a little off the truth.
      const Pose2 guess = offset(truth, 0.02, 1 * kDeg, rng);
      const int dropped = duo::localizer::drop_points_near(scan, guess, *other, 0.21,
                                                           MatcherConfig{}.scan.other_robot_margin);
      EXPECT_GE(dropped, static_cast<int>(on_body.size())) << map->name;
      // And a few wall points right behind it, within the margin.
      EXPECT_LE(dropped, static_cast<int>(on_body.size()) + 10) << map->name;
      for (const auto& p : scan.points)
        EXPECT_EQ(std::count(on_body.begin(), on_body.end(), p.index), 0)
            << map->name << ": reading " << p.index << " on the other robot kept";
      const MatchResult r = matcher.match(scan, offset(truth, 0.10, 10 * kDeg, rng));
      EXPECT_TRUE(within(r, truth, 0.01, 0.5 * kDeg)) << map->name << " " << describe(truth);
    }
    EXPECT_GE(tried, 15) << map->name;
  }
}

//! The map with unmapped clutter: `count` boxes of 0.1-0.4 m (furniture, bags, legs) in the
//! free space away from `keep_clear`.
duo::core::OccupancyGrid cluttered(const ShippedMap& map, const Pose2& keep_clear, int count,
                                   std::mt19937& rng) {
  duo::core::OccupancyGrid grid = map.scenario.grid;
  std::uniform_real_distribution<double> side(0.1, 0.4);
  for (const Pose2& spot : free_poses(map.field, 4 * count, 0.2, rng)) {
    if (count == 0) break;
    if (position_error(spot, keep_clear) < 0.6) continue;
    grid.paint_box(spot.position(), Vec2(side(rng), side(rng)));
    --count;
  }
  return grid;
}

TEST(ScanMatcher, AScanFromElsewhereHasALowQualityAndBeamsBehindWalls) {
  // Kidnapped: the robot is 1 m from where the localiser believes it. The match from the
  // belief either finds the truth again (the right answer) or ends on a pose the scan does
  // not fit: its quality is then below that of a right pose, and many of its beams went
  // through walls. Right poses are measured clean, with 10% spurious short ranges and in
  // unmapped clutter (6 boxes the map does not have).
  Spread right_q, outlier_q, clutter_q, belief_q, wrong_q;
  Spread right_b, outlier_b, clutter_b, belief_b, wrong_b;
  int found_again = 0;
  for (const auto& map : shipped_maps()) {
    std::mt19937 rng{13};
    const ScanMatcher matcher(map->field, MatcherConfig{});
    const auto odometry = odometry_of(standing(Pose2{}), kStart - 0.1, kStart + 0.3);
    const duo::MountPose scanner = ScanOptions{}.scanner;
    for (const Pose2& truth : free_poses(map->field, 40, map->scenario.robot_radius, rng)) {
      const auto rev = synthetic_revolution(map->scenario.grid, standing(truth), kStart, {}, rng);
      const ScanPoints scan = duo::localizer::scan_points(rev, scanner, odometry, rev.end_time());
      const MatchResult good = matcher.match(scan, offset(truth, 0.05, 5 * kDeg, rng));
      right_q.values.push_back(good.quality);
      right_b.values.push_back(good.behind_walls);

      const auto dirty = duo::localizer::scan_points(with_outliers(rev, 0.10, rng), scanner,
                                                     odometry, rev.end_time());
      const MatchResult o = matcher.match(dirty, offset(truth, 0.05, 5 * kDeg, rng));
      outlier_q.values.push_back(o.quality);
      outlier_b.values.push_back(o.behind_walls);

      const auto busy =
          synthetic_revolution(cluttered(*map, truth, 6, rng), standing(truth), kStart, {}, rng);
      const MatchResult c =
          matcher.match(duo::localizer::scan_points(busy, scanner, odometry, busy.end_time()),
                        offset(truth, 0.05, 5 * kDeg, rng));
      if (within(c, truth, 0.02, 1 * kDeg)) {
        clutter_q.values.push_back(c.quality);
        clutter_b.values.push_back(c.behind_walls);
      }

      Pose2 belief;
      do {
        belief = offset(truth, 1.0, 0.0, rng);
      } while (map->field.distance(belief.position()) < map->scenario.robot_radius);
      const auto points = scan.positions();
      const MatchResult there = matcher.assess(points, belief);
      belief_q.values.push_back(there.quality);
      belief_b.values.push_back(there.behind_walls);
      const MatchResult r = matcher.match(scan, belief);
      if (within(r, truth, 0.02, 1 * kDeg)) {
        ++found_again;
        continue;
      }
      wrong_q.values.push_back(r.quality);
      wrong_b.values.push_back(r.behind_walls);
    }
  }
  std::cout << "quality " << right_q.line("right pose") << "\n"
            << "quality " << outlier_q.line("right pose, 10% outliers") << "\n"
            << "quality " << clutter_q.line("right pose, unmapped clutter") << "\n"
            << "quality " << belief_q.line("the belief 1 m off") << "\n"
            << "quality " << wrong_q.line("matched from 1 m off to a wrong pose") << "\n"
            << "behind walls " << right_b.line("right pose") << "\n"
            << "behind walls " << outlier_b.line("right pose, 10% outliers") << "\n"
            << "behind walls " << clutter_b.line("right pose, unmapped clutter") << "\n"
            << "behind walls " << belief_b.line("the belief 1 m off") << "\n"
            << "behind walls " << wrong_b.line("matched from 1 m off to a wrong pose") << "\n"
            << found_again << " of " << right_q.values.size()
            << " matches from 1 m off found the truth again\n";
  // The figures docs/localization.md gives the localiser's threshold from.
  EXPECT_GE(right_q.at(0), 0.95);
  EXPECT_GE(outlier_q.at(0), 0.8);
  EXPECT_GE(clutter_q.values.size(), 190u);
  EXPECT_GT(clutter_q.at(0.05), 0.7);
  EXPECT_GT(wrong_q.values.size(), 20u);
  EXPECT_LT(wrong_q.at(1), 0.7);
  EXPECT_LT(belief_q.at(0.95), 0.3);
  EXPECT_LT(clutter_b.at(1), 0.01);
  EXPECT_GT(belief_b.at(0.5), 0.2);
}

//! The robot drives an arc (v, w) and is at `end` when the revolution ends.
Trajectory arc_ending_at(const Pose2& end, double end_time, double v, double w) {
  return [=](double t) {
    const double a = w * (t - end_time);
    return duo::localizer::compose(end, Pose2{v / w * std::sin(a), v / w * (1 - std::cos(a)), a});
  };
}

TEST(ScanMatcher, ARobotDrivingAndTurningMatchesWithUndistortionAndNotWithout) {
  // 0.2 m/s and 1 rad/s: 4 cm and 0.2 rad within one revolution.
  const ShippedMap& lab = *shipped_maps()[1];
  ASSERT_EQ(lab.name, "lab-8");
  const ScanMatcher matcher(lab.field, MatcherConfig{});
  std::mt19937 rng{17};
  Spread with_xy, with_phi, without_xy, without_phi;
  for (const Pose2& truth : free_poses(lab.field, 40, lab.scenario.robot_radius + 0.05, rng)) {
    duo::localizer::Revolution timing;
    timing.start_time = kStart;
    const auto motion = arc_ending_at(truth, timing.end_time(), 0.2, 1.0);
    const auto rev = synthetic_revolution(lab.scenario.grid, motion, kStart, {}, rng);
    const auto odometry = odometry_of(motion, kStart - 0.5, rev.end_time() + 0.01);
    const duo::MountPose scanner = ScanOptions{}.scanner;
    const Pose2 initial = offset(truth, 0.05, 5 * kDeg, rng);
    const MatchResult a =
        matcher.match(duo::localizer::scan_points(rev, scanner, odometry, rev.end_time()), initial);
    const MatchResult b = matcher.match(
        duo::localizer::scan_points(rev, scanner, odometry, rev.end_time(),
                                    duo::localizer::ScanPointsConfig{.undistort = false}),
        initial);
    with_xy.values.push_back(position_error(a.pose, truth));
    with_phi.values.push_back(heading_error(a.pose, truth));
    without_xy.values.push_back(position_error(b.pose, truth));
    without_phi.values.push_back(heading_error(b.pose, truth));
    EXPECT_TRUE(within(a, truth, 0.01, 0.5 * kDeg)) << describe(truth) << " " << describe(a.pose);
  }
  std::cout << "undistorted: position " << with_xy.line("[m]") << "; heading [deg] max "
            << with_phi.at(1) / kDeg << "\nnot undistorted: position " << without_xy.line("[m]")
            << "; heading [deg] median " << without_phi.at(0.5) / kDeg << ", max "
            << without_phi.at(1) / kDeg << "\n";
  EXPECT_GT(without_phi.at(0.5), 3 * kDeg);  // about half the 11 degrees turned in a revolution
}

//! A corridor 10 m long and 1 m wide: with a 3.5 m scanner in its middle nothing fixes the
//! position along it.
duo::core::OccupancyGrid long_corridor() {
  duo::core::OccupancyGrid grid(200, 30, 0.05);
  for (int ix = 0; ix < 200; ++ix) {
    for (int iy = 0; iy < 5; ++iy) grid.set_occupied(ix, iy, true);
    for (int iy = 25; iy < 30; ++iy) grid.set_occupied(ix, iy, true);
  }
  return grid;
}

TEST(ScanMatcher, ALongCorridorIsReportedDegenerateAlongItsAxis) {
  const auto grid = long_corridor();
  const duo::core::DistanceField field(grid);
  const ScanMatcher matcher(field, MatcherConfig{});
  std::mt19937 rng{19};
  const Pose2 truth{5.0, 0.75, 0.3};
  const auto rev = synthetic_revolution(grid, standing(truth), kStart, {}, rng);
  const auto scan = duo::localizer::scan_points(
      rev, ScanOptions{}.scanner, odometry_of(standing(truth), kStart - 0.1, kStart + 0.3),
      rev.end_time());
  const MatchResult r = matcher.match(scan, Pose2{5.05, 0.8, 0.35});
  EXPECT_NEAR(r.pose.y, truth.y, 0.01);  // across: fixed
  EXPECT_NEAR(r.pose.phi, truth.phi, 0.5 * kDeg);
  EXPECT_LT(r.translation_constraint, 0.01);
  EXPECT_LT(r.min_eigenvalue, 0.01);
  EXPECT_GT(std::abs(r.weakest.x()), 0.99);  // along the corridor
  EXPECT_GT(r.covariance(0, 0), 100 * r.covariance(1, 1));

  // A room walls it in every direction.
  const ShippedMap& lab = *shipped_maps()[1];
  const ScanMatcher in_lab(lab.field, MatcherConfig{});
  const Pose2 middle{1.2, 1.6, 0.3};
  const auto lab_rev = synthetic_revolution(lab.scenario.grid, standing(middle), kStart, {}, rng);
  const MatchResult room = in_lab.match(
      duo::localizer::scan_points(lab_rev, ScanOptions{}.scanner,
                                  odometry_of(standing(middle), kStart - 0.1, kStart + 0.3),
                                  lab_rev.end_time()),
      middle);
  EXPECT_GT(room.translation_constraint, 0.15);
  EXPECT_LT(room.covariance(0, 0), 1e-5);
}

TEST(ScanMatcher, TheCovarianceIsTheScatterOfTheResultsUnderRangeNoise) {
  // 100 revolutions from one pose, each with its own 1 cm noise: the spread of the matches
  // against the covariance the matcher reports (the scatter of independent range noise).
  const ShippedMap& lab = *shipped_maps()[1];
  const ScanMatcher matcher(lab.field, MatcherConfig{});
  std::mt19937 rng{23};
  const Pose2 truth{1.3, 2.0, 0.8};
  const auto odometry = odometry_of(standing(truth), kStart - 0.1, kStart + 0.3);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero(), reported = Eigen::Matrix3d::Zero();
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    const auto rev = synthetic_revolution(lab.scenario.grid, standing(truth), kStart, {}, rng);
    const MatchResult r = matcher.match(
        duo::localizer::scan_points(rev, ScanOptions{}.scanner, odometry, rev.end_time()), truth);
    const Eigen::Vector3d e(r.pose.x - truth.x, r.pose.y - truth.y,
                            duo::core::wrap_angle(r.pose.phi - truth.phi));
    scatter += e * e.transpose() / n;
    reported += r.covariance / n;
  }
  std::cout << "standard deviations of x, y, phi: seen " << std::sqrt(scatter(0, 0)) << ", "
            << std::sqrt(scatter(1, 1)) << ", " << std::sqrt(scatter(2, 2)) << "; reported "
            << std::sqrt(reported(0, 0)) << ", " << std::sqrt(reported(1, 1)) << ", "
            << std::sqrt(reported(2, 2)) << "\n";
  for (int i = 0; i < 3; ++i) {
    // Within a factor 3 in standard deviation (the map's cell edges add a bias the noise
    // model does not know of).
    EXPECT_LT(scatter(i, i), 9 * reported(i, i)) << i;
    EXPECT_GT(scatter(i, i), reported(i, i) / 9) << i;
  }
}

TEST(ScanMatcher, TooFewPointsIsNoMatch) {
  const ShippedMap& lab = *shipped_maps()[1];
  const ScanMatcher matcher(lab.field, MatcherConfig{});
  const std::vector<Vec2> few{{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
  const MatchResult r = matcher.match(few, Pose2{1.2, 1.6, 0.0});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.points_given, 3);
  const MatchResult none = matcher.match(std::vector<Vec2>{}, Pose2{1.2, 1.6, 0.0});
  EXPECT_FALSE(none.converged);
  EXPECT_EQ(none.quality, 0.0);
  EXPECT_EQ(none.pose, (Pose2{1.2, 1.6, 0.0}));
}

TEST(MatcherConfig, ReadsItsSectionsAndRefusesWhatIsWrong) {
  const auto cfg = duo::config::read_text<MatcherConfig>(
      "loss: cauchy\nloss_scale: 0.02\ncoarse: {window_xy: 0.5}\nscan: {decimation: 2}\n",
      "m.yaml");
  EXPECT_EQ(cfg.loss, duo::localizer::MatchLoss::kCauchy);
  EXPECT_EQ(cfg.coarse.window_xy, 0.5);
  EXPECT_EQ(cfg.scan.decimation, 2);
  const auto refused = [](const std::string& yaml) {
    try {
      duo::config::read_text<MatcherConfig>(yaml, "m.yaml");
    } catch (const duo::config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused("loss: tukey\n").find("loss"), std::string::npos);
  EXPECT_NE(refused("outlier_gate: 0.1\ninlier_band: 0.2\n").find("inlier_band"),
            std::string::npos);
  EXPECT_NE(refused("coarse: {step_xy: 0}\n").find("coarse.step_xy"), std::string::npos);
  EXPECT_NE(refused("loss_scal: 0.02\n").find("loss_scal: unknown key"), std::string::npos);
  // The matcher validates a config built in code.
  MatcherConfig bad;
  bad.max_iterations = 0;
  EXPECT_THROW(ScanMatcher(shipped_maps()[1]->field, bad), duo::config::ConfigError);
  // The Cauchy loss converges too.
  std::mt19937 rng{29};
  const ShippedMap& lab = *shipped_maps()[1];
  const ScanMatcher cauchy(lab.field, cfg);
  for (const Pose2& truth : free_poses(lab.field, 10, lab.scenario.robot_radius, rng)) {
    const auto r = cauchy.match(standing_scan(lab, truth, rng), offset(truth, 0.1, 10 * kDeg, rng));
    EXPECT_TRUE(within(r, truth, 0.01, 0.5 * kDeg)) << describe(truth);
  }
}

}  // namespace
