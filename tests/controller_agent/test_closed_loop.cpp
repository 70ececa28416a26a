// Closed-loop tracking on the full dynamics, without DDS (issue 7, "Closed-loop tests").
#include <gtest/gtest.h>

#include <cmath>

#include "duo/controller/model_based_controller.hpp"
#include "duo/controller/mrac_controller.hpp"
#include "support/closed_loop.hpp"
#include "support/figure_eight.hpp"

namespace duo::controller {
namespace {

using testing::Disturbance;
using testing::run_closed_loop;

// The plants below roll without resistance unless a test gives them some: a model that knows
// that feeds none forward.
ModelBasedConfig model_config(double rolling_resistance = 0.0) {
  ModelBasedConfig c;
  c.rolling_resistance = rolling_resistance;
  return c;
}
MracConfig mrac_config() { return {}; }

// The net of a duo: the payload grows to +0.3 kg (13 cubes of 25 g and the net's share), the
// net drags backwards and towards the partner, more as it fills.
Disturbance payload_and_drag() {
  Disturbance d;
  d.payload_max = 0.3;
  d.drag_base = 0.2;
  d.drag_backward = 0.8;
  d.drag_sideways = 0.4;
  return d;
}

TEST(ControllerClosedLoop, ModelBasedTracksWithTrueParameters) {
  ModelBasedController c(model_config());
  const Reference ref(testing::figure_eight({}));
  const auto r = run_closed_loop(c, ref, RobotParams::table_one(), {});
  std::printf("model, true parameters: rms %.2f mm, max %.2f mm\n", r.rms * 1e3, r.max * 1e3);
  EXPECT_LT(r.rms, 0.005);
  EXPECT_LT(r.max, 0.010);
}

// Eq. 18 is feedforward: a force its model lacks is never made up. The simulated robot's
// wheels roll against C_rr = 0.03 (0.42 N on the 1.43 kg robot): the printed frictionless
// model leaves it about 0.1 m/s short, as `duo demo --controller model` was before the
// nominal model knew it (docs/control.md).
TEST(ControllerClosedLoop, ModelBasedTracksOnlyWhenItKnowsTheRollingResistance) {
  const Reference ref(testing::figure_eight({}));
  testing::Disturbance rolling;
  rolling.rolling_resistance = 0.03;
  ModelBasedController knows(model_config(0.03)), lacks(model_config(0.0));
  const auto rk = run_closed_loop(knows, ref, RobotParams::table_one(), rolling);
  const auto rl = run_closed_loop(lacks, ref, RobotParams::table_one(), rolling);
  std::printf(
      "rolling resistance 0.03: model knowing it rms %.2f mm (max %.2f), "
      "frictionless model rms %.1f mm (max %.1f)\n",
      rk.rms * 1e3, rk.max * 1e3, rl.rms * 1e3, rl.max * 1e3);
  EXPECT_LT(rk.rms, 0.005);
  EXPECT_LT(rk.max, 0.010);
  EXPECT_GT(rl.rms, 10 * rk.rms);
}

TEST(ControllerClosedLoop, MracTracksWithTrueParameters) {
  MracController c(mrac_config());
  const Reference ref(testing::figure_eight({}));
  const auto r = run_closed_loop(c, ref, RobotParams::table_one(), {});
  std::printf("mrac, true parameters: rms %.2f mm, max %.2f mm\n", r.rms * 1e3, r.max * 1e3);
  EXPECT_LT(r.rms, 0.005);
  EXPECT_LT(r.max, 0.010);
}

TEST(ControllerClosedLoop, BothTrackAFigureEightDrivenBackwards) {
  testing::FigureEight f;
  f.backwards = true;
  const Reference ref(testing::figure_eight(f));
  ModelBasedController m(model_config());
  MracController a(mrac_config());
  const auto rm = run_closed_loop(m, ref, RobotParams::table_one(), {});
  const auto ra = run_closed_loop(a, ref, RobotParams::table_one(), {});
  EXPECT_LT(rm.rms, 0.005);
  EXPECT_LT(ra.rms, 0.005);
}

// Plans point a robot up to 0.35 rad away from its motion (plan.md, check 8); the lab-8 plans
// do by 0.3 rad for metres. Tracking the plan's own headings settles 0.1 m to the side; the
// reference follows the motion instead (headings_along_motion).
TEST(ControllerClosedLoop, BothTrackAFigureEightWhosePlanPointsThirtyDegreesOff) {
  auto points = testing::figure_eight({});
  for (auto& p : points) p.phi = wrap_angle(p.phi + 0.3);
  const Reference ref(points);
  ModelBasedController m(model_config());
  MracController a(mrac_config());
  const auto rm = run_closed_loop(m, ref, RobotParams::table_one(), {});
  const auto ra = run_closed_loop(a, ref, RobotParams::table_one(), {});
  std::printf("plan headings 0.3 rad off: model rms %.2f mm, mrac rms %.2f mm (max %.2f mm)\n",
              rm.rms * 1e3, ra.rms * 1e3, ra.max * 1e3);
  EXPECT_LT(rm.rms, 0.005);
  EXPECT_LT(ra.rms, 0.005);
  EXPECT_LT(ra.max, 0.010);
}

TEST(ControllerClosedLoop, MracBeatsModelBasedUnderPayloadAndDrag) {
  const Reference ref(testing::figure_eight({}));
  ModelBasedController m(model_config());
  MracController a(mrac_config());
  const auto rm = run_closed_loop(m, ref, RobotParams::table_one(), payload_and_drag());
  const auto ra = run_closed_loop(a, ref, RobotParams::table_one(), payload_and_drag());
  std::printf(
      "payload+drag: model rms %.1f mm (max %.1f), mrac rms %.1f mm (max %.1f); "
      "mrac estimates: payload %.3f kg, drag %.3f N\n",
      rm.rms * 1e3, rm.max * 1e3, ra.rms * 1e3, ra.max * 1e3, ra.final_state->payload_mass,
      ra.final_state->drag_force);
  EXPECT_LT(ra.rms, 0.5 * rm.rms);
  EXPECT_LT(ra.rms, 0.03);
  // What it learned points the right way: a backwards drag is a positive drag estimate.
  EXPECT_GT(ra.final_state->drag_force, 0.0);
}

TEST(ControllerClosedLoop, AdaptedParametersStayBoundedOverTenMinutesWithPoseNoise) {
  testing::FigureEight f;
  f.laps = 11;  // just over 10 minutes
  const Reference ref(testing::figure_eight(f));
  ASSERT_GT(ref.end_time(), 600.0);
  MracConfig cfg = mrac_config();
  MracController a(cfg);
  Disturbance d = payload_and_drag();
  d.pose_noise = 0.002;
  d.heading_noise = 0.01;
  d.speed_noise = 0.005;  // per wheel, as the bridge's 500 Hz wheel speeds
  const auto r = run_closed_loop(a, ref, RobotParams::table_one(), d);
  std::printf(
      "10 min, noisy: rms %.1f mm, max %.1f mm, max |Delta_X| %.3f |Delta_m| %.3f "
      "|Delta_b| %.3f\n",
      r.rms * 1e3, r.max * 1e3, r.max_abs_delta_x, r.max_abs_delta_m, r.max_abs_delta_b);
  ASSERT_TRUE(r.finite);
  // Bounded by the laws themselves (sigma-modification), not by running into the projection.
  EXPECT_LT(r.max_abs_delta_x, 0.5 * cfg.bound_x);
  EXPECT_LT(r.max_abs_delta_m, 0.5 * cfg.bound_m);
  EXPECT_LT(r.max_abs_delta_b, 0.5 * cfg.bound_b);
  EXPECT_LT(std::abs(r.final_state->drag_force - 1.0), 0.3);
  EXPECT_LT(r.rms, 0.03);
}

}  // namespace
}  // namespace duo::controller
