#pragma once
// The settings of scan matching on the known map (docs/localization.md, "Scan matching"): how
// a revolution becomes points, the robust fit on the distance field, and the coarse search of
// the start and of relocalisation. One `MatcherConfig` holds the three, so the localiser's
// configuration has one `matcher:` section; each stage takes its own part.

#include <array>
#include <numbers>
#include <utility>

#include "duo/common/config/fields.hpp"

namespace duo::localizer {

//! A revolution turned into points in base_footprint (scan_points.hpp).
struct ScanPointsConfig {
  int decimation{1};                // every k-th reading
  bool undistort{true};             // move each reading by the odometry's motion to the reference
  double other_robot_margin{0.05};  // [m] beyond the other robot's radius, its beams dropped

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("decimation", decimation, "", Rule::in(1, 90), "keep every k-th reading (1: all 360)");
    a.field("undistort", undistort, "", {},
            "move each reading by the robot's odometry motion between its instant and the "
            "revolution's end");
    a.field("other_robot_margin", other_robot_margin, "m", Rule::in(0, 1),
            "beams within the other robot's radius plus this are dropped");
  }
};

//! Where the coarse search looks around a pose and how it scores (coarse_search.hpp).
struct CoarseSearchConfig {
  double window_xy{0.3};                             // [m] either side of the centre, x and y
  double window_phi{30.0 * std::numbers::pi / 180};  // [rad] either side of the centre
  double step_xy{0.05};                              // [m] grid spacing of the candidates
  double step_phi{1.0 * std::numbers::pi / 180};     // [rad]
  double sigma{0.05};      // [m] of the likelihood exp(-d^2 / (2 sigma^2)) per point
  int decimation{4};       // every k-th point scores a candidate
  int refine{5};           // best candidates refined by the matcher
  double separation{0.1};  // [m] the refined candidates at least this far apart (or 3 steps_phi)

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("window_xy", window_xy, "m", Rule::in(0, 5),
            "searched either side of the centre pose, in x and in y");
    a.field("window_phi", window_phi, "rad", Rule::in(0, std::numbers::pi),
            "searched either side of the centre heading");
    a.field("step_xy", step_xy, "m", Rule::above_up_to(0, 1), "spacing of the candidate grid");
    a.field("step_phi", step_phi, "rad", Rule::above_up_to(0, 0.5),
            "spacing of the candidate headings");
    a.field("sigma", sigma, "m", Rule::above_up_to(0, 1),
            "width of each point's likelihood exp(-d^2 / (2 sigma^2)) on the distance field");
    a.field("decimation", decimation, "", Rule::in(1, 90),
            "every k-th point scores a candidate (the refinement uses all)");
    a.field("refine", refine, "", Rule::in(1, 100), "best candidates refined by the matcher");
    a.field("separation", separation, "m", Rule::in(0, 5),
            "refined candidates at least this far apart in position, or 3 heading steps");
    a.check(step_xy <= 2 * window_xy || window_xy == 0, "step_xy",
            "must be at most twice window_xy");
  }
};

//! The robust loss of each point's residual.
enum class MatchLoss { kHuber, kCauchy };
constexpr auto enum_table(MatchLoss) {
  return std::array{std::pair{MatchLoss::kHuber, "huber"}, std::pair{MatchLoss::kCauchy, "cauchy"}};
}
static_assert(enum_table_complete(enum_table(MatchLoss{}), MatchLoss::kCauchy));
inline const char* to_string(MatchLoss l) { return config::enum_name(l); }

//! The robust fit of points to the distance field (scan_matcher.hpp).
struct MatcherConfig {
  MatchLoss loss{MatchLoss::kHuber};
  double loss_scale{0.03};    // [m] where the loss turns from quadratic to robust
  double outlier_gate{0.25};  // [m] |residual| beyond this: the point is out of the fit
  double initial_gate{1.0};   // [m] the gate of the first iteration, shrinking to outlier_gate
  double inlier_band{0.05};   // [m] |residual| within this counts for the quality
  int max_iterations{40};
  double step_tolerance{1e-5};  // [m] and [rad]: a smaller step has converged
  double min_sigma{0.005};      // [m] floor of the residual scale of the covariance
  int min_points{20};           // fewer in the fit: no result (converged false)
  ScanPointsConfig scan;
  CoarseSearchConfig coarse;

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("loss", loss, "", {}, "robust loss of each point's distance: huber or cauchy");
    a.field("loss_scale", loss_scale, "m", Rule::above_up_to(0, 1),
            "the loss is quadratic up to about this residual, robust beyond");
    a.field("outlier_gate", outlier_gate, "m", Rule::above_up_to(0, 5),
            "a point whose residual stays beyond this is dropped from the fit");
    a.field("initial_gate", initial_gate, "m", Rule::above_up_to(0, 5),
            "the gate of the first iteration; it halves each iteration down to outlier_gate");
    a.field("inlier_band", inlier_band, "m", Rule::above_up_to(0, 1),
            "a point within this of the map counts as matched (the quality)");
    a.field("max_iterations", max_iterations, "", Rule::in(1, 1000),
            "Levenberg-Marquardt iterations at most");
    a.field("step_tolerance", step_tolerance, "m", Rule::above_up_to(0, 0.1),
            "a step smaller than this (in m and rad) has converged");
    a.field("min_sigma", min_sigma, "m", Rule::above_up_to(0, 1),
            "floor of the residual scale the covariance is scaled by");
    a.field("min_points", min_points, "", Rule::in(3, 100000),
            "fewer points in the fit than this: no match");
    a.section("scan", scan, "a revolution turned into points");
    a.section("coarse", coarse, "the coarse search at the start and on relocalisation");
    a.check(initial_gate >= outlier_gate, "initial_gate", "must be at least outlier_gate");
    a.check(inlier_band <= outlier_gate, "inlier_band", "must be at most outlier_gate");
  }
};

}  // namespace duo::localizer
