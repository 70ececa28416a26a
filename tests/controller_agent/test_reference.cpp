// The cubic spline and the reference built from a plan trajectory.
#include <gtest/gtest.h>

#include <cmath>

#include "duo/controller/reference.hpp"
#include "support/figure_eight.hpp"

namespace duo::controller {
namespace {

TEST(ControllerSpline, InterpolatesKnotsWithClampedEndsAndContinuousCurvature) {
  const std::vector<double> t{0, 0.2, 0.5, 0.7, 1.2}, y{0, 0.3, -0.1, 0.4, 1.0};
  const CubicSpline s(t, y);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(s.at(t[i]).value, y[i], 1e-12);
  EXPECT_NEAR(s.at(1e-9).first, 0.0, 1e-6);
  EXPECT_NEAR(s.at(1.2 - 1e-9).first, 0.0, 1e-6);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    const double h = 1e-9;
    EXPECT_NEAR(s.at(t[i] - h).second, s.at(t[i] + h).second, 1e-5);
    EXPECT_NEAR(s.at(t[i] - h).first, s.at(t[i] + h).first, 1e-6);
  }
  // Derivatives agree with finite differences inside a segment.
  const double tm = 0.61, h = 1e-6;
  EXPECT_NEAR(s.at(tm).first, (s.at(tm + h).value - s.at(tm - h).value) / (2 * h), 1e-6);
  EXPECT_NEAR(s.at(tm).second, (s.at(tm + h).first - s.at(tm - h).first) / (2 * h), 1e-5);
}

TEST(ControllerSpline, HoldsItsEndsAtRestOutsideTheKnots) {
  const CubicSpline s({0, 1}, {2, 3});
  EXPECT_EQ(s.at(-1).value, 2);
  EXPECT_EQ(s.at(5).value, 3);
  EXPECT_EQ(s.at(5).first, 0);
  EXPECT_EQ(s.at(-1).second, 0);
}

TEST(ControllerSpline, RejectsBadKnots) {
  EXPECT_THROW(CubicSpline({0}, {1}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0, 1}, {1}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0, 0}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0, NAN}, {1, 2}), std::invalid_argument);
  try {
    CubicSpline({0, 1, 0.5}, {0, 0, 0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("knot 2"), std::string::npos);
  }
}

TEST(ControllerReference, ForwardStraightLineHasPositiveSpeedAndNoTurn) {
  std::vector<PlanPoint> pts;
  for (int i = 0; i <= 20; ++i) pts.push_back({0.2 * i, 0.05 * i, 1.0, 0.0});
  const Reference ref(pts);
  const ReferenceSample mid = ref.at(2.0);
  EXPECT_NEAR(mid.v.x(), 0.25, 0.01);
  EXPECT_NEAR(mid.v.y(), 0.0, 1e-12);
  EXPECT_NEAR(mid.q.y(), 1.0, 1e-12);
  EXPECT_NEAR(ref.at(0).v.x(), 0.0, 1e-12);  // starts at rest
  EXPECT_NEAR(ref.at(4.0).v.x(), 0.0, 1e-12);
}

TEST(ControllerReference, BackingUpGivesNegativeLinearSpeed) {
  std::vector<PlanPoint> pts;
  for (int i = 0; i <= 20; ++i) pts.push_back({0.2 * i, -0.05 * i, 0.0, 0.0});  // faces +x
  const Reference ref(pts);
  EXPECT_NEAR(ref.at(2.0).v.x(), -0.25, 0.01);
  EXPECT_LT(ref.at(2.0).v.x(), 0.0);
}

TEST(ControllerReference, HeadingIsUnwrappedAcrossPi) {
  std::vector<PlanPoint> pts;
  for (int i = 0; i <= 10; ++i) pts.push_back({0.2 * i, 0, 0, wrap_angle(3.0 + 0.05 * i)});
  const Reference ref(pts);
  for (double t = 0.05; t < 2.0; t += 0.05) {
    // 0.25 rad/s in the middle (the clamped ends overshoot a little); a 2 pi jump would
    // show as tens of rad/s.
    EXPECT_LT(std::abs(ref.at(t).v.y()), 0.4) << t;
  }
  EXPECT_NEAR(ref.at(1.0).v.y(), 0.25, 0.01);
  EXPECT_NEAR(ref.at(2.0).q.z(), 3.5, 1e-12);
}

TEST(ControllerReference, VelocityDerivativesMatchFiniteDifferences) {
  const Reference ref(testing::figure_eight({}));
  for (double t = 1.0; t < 50.0; t += 1.37) {
    const double h = 1e-5;
    const ReferenceSample a = ref.at(t - h), b = ref.at(t + h), m = ref.at(t);
    EXPECT_NEAR(m.v_dot.x(), (b.v.x() - a.v.x()) / (2 * h), 1e-4) << t;
    EXPECT_NEAR(m.v_dot.y(), (b.v.y() - a.v.y()) / (2 * h), 1e-4) << t;
    EXPECT_NEAR(m.v.y(), (b.q.z() - a.q.z()) / (2 * h), 1e-5) << t;
    EXPECT_LE(std::abs(m.v.x()), 0.25);
  }
}

TEST(ControllerReference, FigureEightIsDifferentialDriveConsistent) {
  const Reference ref(testing::figure_eight({}));
  double worst = 0;
  for (double t = 0; t < ref.end_time(); t += 0.05)
    worst = std::max(worst, ref.at(t).lateral_speed);
  EXPECT_LT(worst, 0.01);  // interpolation leaves under 1 cm/s sideways
}

// A plan that moves along x while pointing 0.3 rad away (check 8 allows 0.35), every 0.2 s.
std::vector<PlanPoint> crabbing(double speed, double heading, int n = 20) {
  std::vector<PlanPoint> p;
  for (int i = 0; i < n; ++i) p.push_back({0.2 * i, 1.0 + speed * 0.2 * i, 2.0, heading});
  return p;
}

TEST(ControllerReference, HeadingsTurnAlongTheMotionAndTheEndsHoldThePlansPoses) {
  const auto along = headings_along_motion(crabbing(0.2, 0.3));
  for (std::size_t i = 0; i < along.size(); ++i) EXPECT_NEAR(along[i].phi, 0.0, 1e-12) << i;
  const Reference ref(crabbing(0.2, 0.3));
  for (double t = 0.0; t <= ref.end_time(); t += 0.1) {
    EXPECT_LT(ref.at(t).lateral_speed, 1e-9) << t;
    EXPECT_NEAR(ref.at(t).q.z(), 0.0, 1e-9) << t;
  }
  EXPECT_NEAR(ref.at(2.0).v.x(), 0.2, 0.01);
  // Waiting for the start and holding after the end: the plan's own poses, at rest.
  for (const double t : {-1.0, ref.end_time() + 1.0}) {
    const ReferenceSample r = ref.at(t);
    EXPECT_DOUBLE_EQ(r.q.z(), 0.3) << t;
    EXPECT_EQ(r.v, Vec2::Zero()) << t;
    EXPECT_EQ(r.v_dot, Vec2::Zero()) << t;
  }
  EXPECT_DOUBLE_EQ(ref.at(ref.end_time() + 1.0).q.x(), 1.0 + 0.2 * 0.2 * 19);
  EXPECT_TRUE(ref.at(-1.0).before_start);
  EXPECT_TRUE(ref.at(ref.end_time() + 1.0).after_end);
}

TEST(ControllerReference, APlanThatBacksUpKeepsFacingAwayFromItsMotion) {
  const auto along = headings_along_motion(crabbing(-0.2, 0.2));
  for (std::size_t i = 0; i < along.size(); ++i) EXPECT_NEAR(along[i].phi, 0.0, 1e-12) << i;
  EXPECT_NEAR(Reference(crabbing(-0.2, 0.2)).at(2.0).v.x(), -0.2, 0.01);
}

TEST(ControllerReference, TurningInPlaceKeepsThePlansHeadingsAndSlowMotionBlends) {
  std::vector<PlanPoint> turn;
  for (int i = 0; i < 10; ++i) turn.push_back({0.2 * i, 1.0 + 0.0005 * i, 2.0, 0.1 * i});
  const auto kept = headings_along_motion(turn);  // 4.5 mm in all: turning in place
  for (std::size_t i = 0; i < turn.size(); ++i) EXPECT_DOUBLE_EQ(kept[i].phi, turn[i].phi) << i;
  // Three points 1 cm apart: 2 cm of steps in all, halfway between kTurnInPlaceChord and
  // kAlongMotionChord: every point turns half the offset.
  for (const PlanPoint& p : headings_along_motion(crabbing(0.05, 0.3, 3))) {
    EXPECT_NEAR(p.phi, 0.15, 1e-9);
  }
}

TEST(ControllerReference, APlanCreepingSidewaysTurnsAlongItsMotionOverAWiderWindow) {
  // 2 cm/s (4 mm a step) with the heading 0.25 rad off: the steps in and out are only 8 mm,
  // the window widens until it has 3 cm of them.
  const auto along = headings_along_motion(crabbing(0.02, 0.25, 40));
  for (std::size_t i = 0; i < along.size(); ++i) EXPECT_NEAR(along[i].phi, 0.0, 1e-12) << i;
}

TEST(ControllerReference, AStepBackAtACuspKeepsTheHeading) {
  // Forward 5 cm, back 5 cm, heading 0.2 all along: the steps agree once the backward one is
  // reversed, so the cusp keeps its direction of travel instead of turning across.
  const std::vector<PlanPoint> cusp{{0, 0, 0, 0.2}, {0.2, 0.05, 0, 0.2}, {0.4, 0, 0, 0.2}};
  for (const PlanPoint& p : headings_along_motion(cusp)) EXPECT_NEAR(p.phi, 0.0, 1e-12);
}

TEST(ControllerReference, RejectsBadTrajectories) {
  EXPECT_THROW(Reference({{0, 0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Reference({{0, 0, 0, 0}, {0, 1, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Reference({{0, 0, 0, 0}, {0.2, INFINITY, 0, 0}}), std::invalid_argument);
}

TEST(ControllerReference, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-15);
}

}  // namespace
}  // namespace duo::controller
