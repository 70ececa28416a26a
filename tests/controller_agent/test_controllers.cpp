// Eq. 19's law and its derivative, Eq. 18 and the MRAC laws, one cycle at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "duo/controller/model_based_controller.hpp"
#include "duo/controller/mrac_controller.hpp"
#include "duo/controller/plant.hpp"
#include "support/figure_eight.hpp"

namespace duo::controller {
namespace {

TEST(ControllerTrackingLaw, ZeroErrorGivesTheReferenceVelocity) {
  ReferenceSample ref;
  ref.q = {1.0, 2.0, 0.5};
  ref.v = {0.2, 0.3};
  const auto d = desired_velocity({}, 0.02, ref.q, ref.v, ref);
  EXPECT_NEAR(d.v_d.x(), 0.2, 1e-15);
  EXPECT_NEAR(d.v_d.y(), 0.3, 1e-15);
  EXPECT_NEAR(d.errors.position(), 0.0, 1e-15);
}

TEST(ControllerTrackingLaw, ErrorsAreInTheRobotFrame) {
  // Robot at the origin facing +y; the reference 0.1 m ahead of it (at +y) is e_x = 0.1.
  const TrackingErrors e = tracking_errors({0, 0, M_PI / 2}, {0.0, 0.1, M_PI / 2 + 0.2});
  EXPECT_NEAR(e.ex, 0.1, 1e-15);
  EXPECT_NEAR(e.ey, 0.0, 1e-15);
  EXPECT_NEAR(e.ephi, 0.2, 1e-15);
  // A reference to the robot's left is e_y > 0, and omega^d turns towards it when moving.
  ReferenceSample ref;
  ref.q = {-0.05, 0.0, M_PI / 2};
  ref.v = {0.2, 0.0};
  const auto d = desired_velocity({}, 0.0, {0, 0, M_PI / 2}, {0.2, 0.0}, ref);
  EXPECT_GT(d.v_d.y(), 0.0);
}

TEST(ControllerTrackingLaw, HeadingErrorIsWrapped) {
  const TrackingErrors e = tracking_errors({0, 0, 3.1}, {0, 0, -3.1});
  EXPECT_NEAR(e.ephi, 2 * M_PI - 6.2, 1e-12);
}

// The analytic v^d' must be the time derivative of v^d along the actual motion.
TEST(ControllerTrackingLaw, DerivativeMatchesFiniteDifferenceAlongAMotion) {
  for (const RobotParams& p : {RobotParams::table_one(), RobotParams::paper_geometry()}) {
    const Reference ref(testing::figure_eight({}));
    Plant plant(p, ref.at(0).q + Vec3(0.03, -0.02, 0.1));
    const TrackingGains g;
    const double h = 1e-4;
    for (int k = 0; k < 20000; ++k) {
      const double t = k * h;
      const Vec2 tau{0.02 * std::sin(0.7 * t) + 0.01, 0.015 * std::cos(0.3 * t) + 0.01};
      if (k % 2000 == 1000) {
        const auto d0 = desired_velocity(g, p.point_offset, plant.q(), plant.v(), ref.at(t));
        Plant ahead = plant;
        ahead.step(tau, h);
        const auto d1 = desired_velocity(g, p.point_offset, ahead.q(), ahead.v(), ref.at(t + h));
        const Vec2 fd = (d1.v_d - d0.v_d) / h;
        EXPECT_NEAR(d0.v_d_dot.x(), fd.x(), 2e-3 * (1 + std::abs(fd.x()))) << t;
        EXPECT_NEAR(d0.v_d_dot.y(), fd.y(), 2e-3 * (1 + std::abs(fd.y()))) << t;
      }
      plant.step(tau, h);
    }
  }
}

TEST(ControllerTrackingLaw, RejectsNonPositiveGains) {
  TrackingGains g;
  g.k2 = 0;
  EXPECT_THROW(duo::config::validate(g, "test", "tracking"), duo::config::ConfigError);
  g = {};
  g.k1 = NAN;
  EXPECT_THROW(duo::config::validate(g, "test", "tracking"), duo::config::ConfigError);
}

TEST(ControllerSaturation, ScalesBothWheelsTogether) {
  const Saturated s = saturate({3.0, -1.5}, 1.5);
  EXPECT_TRUE(s.saturated);
  EXPECT_NEAR(s.tau.x(), 1.5, 1e-15);
  EXPECT_NEAR(s.tau.y(), -0.75, 1e-15);
  EXPECT_FALSE(saturate({1.0, -1.5}, 1.5).saturated);
  const Saturated n = saturate({NAN, 0.0}, 1.5);
  EXPECT_TRUE(n.saturated);
  EXPECT_EQ(n.tau, Vec2::Zero());
}

ControlInput straight_line_input(double v_actual, double accel_ref) {
  ControlInput in;
  in.q = {0, 0, 0};
  in.v = {v_actual, 0};
  in.ref.q = {0, 0, 0};
  in.ref.v = {0.2, 0};
  in.ref.v_dot = {accel_ref, 0};
  return in;
}

ModelBasedConfig frictionless() {
  ModelBasedConfig c;
  c.rolling_resistance = 0;
  return c;
}

TEST(ControllerModelBased, IsTheInverseDynamicsOfTheReferenceWhenOnTrack) {
  ModelBasedController c(frictionless());
  const auto out = c.compute(straight_line_input(0.2, 0.1));
  // m nu' = (tau_r + tau_l) / r, equal wheels when going straight.
  const double expected = 1.43 * 0.1 * 0.033 / 2.0;
  EXPECT_NEAR(out.torque.left, expected, 1e-12);
  EXPECT_NEAR(out.torque.right, expected, 1e-12);
  EXPECT_FALSE(out.saturated);
}

TEST(ControllerModelBased, FeedsTheRollingResistanceForwardAgainstEachWheelsDesiredSpeed) {
  ModelBasedConfig cfg;
  cfg.rolling_resistance = 0.03;
  ModelBasedController with(cfg), without(frictionless());
  const double per_wheel = 0.033 * 0.03 * 1.43 * 9.81 / 2.0;  // r C_rr m g / 2
  const auto in = straight_line_input(0.2, 0.1);
  const auto a = with.compute(in), b = without.compute(in);
  EXPECT_NEAR(a.torque.left - b.torque.left, per_wheel, 1e-9);
  EXPECT_NEAR(a.torque.right - b.torque.right, per_wheel, 1e-9);
  // Backwards it pushes backwards; turning in place, each wheel against its own direction.
  const Vec2 back = rolling_resistance_torque(cfg.model, 0.03, Vec2(-0.2, 0.0));
  EXPECT_NEAR(back.x(), -per_wheel, 1e-9);
  EXPECT_NEAR(back.y(), -per_wheel, 1e-9);
  const Vec2 spin = rolling_resistance_torque(cfg.model, 0.03, Vec2(0.0, 1.0));
  EXPECT_NEAR(spin.x(), per_wheel, 1e-6);   // right wheel forward
  EXPECT_NEAR(spin.y(), -per_wheel, 1e-6);  // left wheel backward
  // To stand is to need none: no torque that would creep the robot off its rest.
  EXPECT_EQ(rolling_resistance_torque(cfg.model, 0.03, Vec2::Zero()), Vec2::Zero());
}

TEST(ControllerModelBased, SaturatesAtTheConfiguredLimit) {
  ModelBasedConfig cfg;
  cfg.torque_limit = 0.01;
  ModelBasedController c(cfg);
  const auto out = c.compute(straight_line_input(0.2, 5.0));
  EXPECT_TRUE(out.saturated);
  EXPECT_NEAR(std::max(std::abs(out.torque.left), std::abs(out.torque.right)), 0.01, 1e-15);
}

TEST(ControllerMrac, EqualsTheModelBasedCommandWithZeroEstimatesAndNoError) {
  MracController a({});
  ModelBasedController m(frictionless());  // MRAC's nominal model has none: it learns it
  const auto in = straight_line_input(0.2, 0.1);
  const auto oa = a.compute(in), om = m.compute(in);
  EXPECT_NEAR(oa.torque.left, om.torque.left, 1e-12);
  EXPECT_NEAR(oa.torque.right, om.torque.right, 1e-12);
}

TEST(ControllerMrac, LyapunovMatrixSolvesTheLyapunovEquation) {
  MracConfig cfg;
  cfg.k = {4.0, 9.0};
  cfg.q = {2.0, 3.0};
  MracController a(cfg);
  const Mat2 am = -Mat2(cfg.k.asDiagonal());
  const Mat2 p = a.lyapunov_p();
  EXPECT_TRUE((am.transpose() * p + p * am).isApprox(-Mat2(cfg.q.asDiagonal())));
}

TEST(ControllerMrac, ASlowRobotLearnsToPushHarder) {
  MracController a({});
  const auto in = straight_line_input(0.15, 0.0);  // slower than v^d = 0.2
  const auto first = a.compute(in);
  for (int i = 0; i < 50; ++i) a.compute(in);
  const auto later = a.compute(in);
  EXPECT_GT(later.torque.left, first.torque.left);
  EXPECT_LT(a.adaptive_state()->delta_b.x(), 0.0);  // Delta_b* = -Mbar_k^-1 f
  EXPECT_GT(a.adaptive_state()->drag_force, 0.0);   // reads as a backwards drag
}

TEST(ControllerMrac, FreezesAdaptationWhileSaturatedOrAskedTo) {
  MracConfig cfg;
  cfg.torque_limit = 1e-4;
  MracController a(cfg);
  auto in = straight_line_input(0.15, 1.0);
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(a.compute(in).saturated);
  EXPECT_EQ(a.adaptive_state()->delta_b, Vec2::Zero());
  EXPECT_EQ(a.adaptive_state()->delta_x, Mat2::Zero());
  MracController b({});
  in = straight_line_input(0.15, 0.0);
  in.adapt = false;
  for (int i = 0; i < 100; ++i) b.compute(in);
  EXPECT_EQ(b.adaptive_state()->delta_m, Mat2::Zero());
}

TEST(ControllerMrac, ProjectionKeepsEstimatesInsideTheirBounds) {
  MracConfig cfg;
  cfg.bound_b = 0.05;
  cfg.bound_x = 0.02;
  cfg.bound_m = 0.01;
  cfg.sigma = 0.0;
  MracController a(cfg);
  const auto in = straight_line_input(0.0, 0.2);  // a stalled robot: the error never closes
  for (int i = 0; i < 5000; ++i) a.compute(in);
  const AdaptiveState st = *a.adaptive_state();
  EXPECT_LE(st.delta_b.cwiseAbs().maxCoeff(), 0.05);
  EXPECT_NEAR(st.delta_b.x(), -0.05, 1e-12);  // at the bound, not beyond
  EXPECT_LE(st.delta_x.cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LE(st.delta_m.cwiseAbs().maxCoeff(), 0.01);
  a.reset();
  EXPECT_EQ(a.adaptive_state()->delta_b, Vec2::Zero());
}

TEST(ControllerMrac, SigmaModificationLeaksEstimatesBackWhenTheErrorIsGone) {
  MracController a({});
  for (int i = 0; i < 100; ++i) a.compute(straight_line_input(0.15, 0.0));
  const double learned = std::abs(a.adaptive_state()->delta_b.x());
  for (int i = 0; i < 100; ++i) a.compute(straight_line_input(0.2, 0.0));
  EXPECT_LT(std::abs(a.adaptive_state()->delta_b.x()), learned);
}

TEST(ControllerMrac, RejectsBadConfigNamingTheKey) {
  const auto refusal = [](const MracConfig& cfg) -> std::string {
    try {
      MracController c{cfg};
    } catch (const duo::config::ConfigError& e) {
      return e.key_path();
    }
    return "accepted";
  };
  MracConfig cfg;
  cfg.k = {0.0, 1.0};
  EXPECT_EQ(refusal(cfg), "k");
  cfg = {};
  cfg.bound_m = 1.5;
  EXPECT_EQ(refusal(cfg), "bound_m");
  cfg = {};
  cfg.sigma = -1;
  EXPECT_EQ(refusal(cfg), "sigma");
  cfg = {};
  cfg.torque_limit = 0;
  EXPECT_EQ(refusal(cfg), "torque_limit");
  cfg = {};
  cfg.model.inertia = 0;
  EXPECT_EQ(refusal(cfg), "robot.inertia");
  cfg = {};
  cfg.gains.k3 = -1;
  EXPECT_EQ(refusal(cfg), "tracking.k3");
}

}  // namespace
}  // namespace duo::controller
