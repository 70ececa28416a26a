// The strict YAML config of duo-controller (duo::config field lists), the shipped defaults
// file, and the controllers' model built from the robot description.
#include <gtest/gtest.h>

#include "duo/controller/agent_config.hpp"

namespace duo::controller {
namespace {

AgentConfig read(const std::string& yaml) {
  return duo::config::read_text<AgentConfig>(yaml, "test.yaml");
}

std::string refusal(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const duo::config::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ControllerConfig, ReadsEverySectionOverTheDefaults) {
  const auto c = read(R"(
controller: {kind: model, partner: bob, require_partner: false, rate_hz: 50, point_offset: 0.01}
tracking: {k1: 2.0}
mrac: {k: [5, 6], gamma_b: [100, 50], sigma: 0.2}
model: {velocity_feedback: [1, 2]}
safety: {pose_timeout: 0.2, hold_time: 1.0}
velocity: {source: joint_states}
)");
  EXPECT_EQ(c.controller.kind, ControllerKind::kModel);
  EXPECT_EQ(c.controller.partner, "bob");
  EXPECT_FALSE(c.controller.require_partner);
  EXPECT_EQ(c.controller.rate_hz, 50);
  EXPECT_EQ(c.tracking.k1, 2.0);
  EXPECT_EQ(c.tracking.k2, TrackingGains{}.k2);
  EXPECT_EQ(c.mrac.k, Vec2(5, 6));
  EXPECT_EQ(c.mrac.gamma_b, Vec2(100, 50));
  EXPECT_EQ(c.mrac.sigma, 0.2);
  EXPECT_EQ(c.model.velocity_feedback, Vec2(1, 2));
  EXPECT_EQ(c.safety.pose_timeout, 0.2);
  EXPECT_EQ(c.velocity.source, VelocitySource::kJointStates);
  EXPECT_STREQ(to_string(c.velocity.source), "joint_states");
  EXPECT_STREQ(to_string(c.controller.kind), "model");
}

TEST(ControllerConfig, BothControllersShareTheTrackingGainsAndTheDescribedRobot) {
  auto c = read("controller: {point_offset: 0.01}\ntracking: {k1: 2.0}\nmrac: {sigma: 0.2}\n");
  duo::RobotDescription robot;
  robot.mass = 1.6;
  robot.torque_limit = 1.0;
  const MracConfig m = c.mrac_config(robot);
  const ModelBasedConfig b = c.model_based_config(robot);
  EXPECT_EQ(m.model, robot_params(robot, 0.01));
  EXPECT_EQ(b.model, m.model);
  EXPECT_EQ(m.model.mass, 1.6);
  EXPECT_EQ(m.model.point_offset, 0.01);
  EXPECT_EQ(m.model.half_track, 0.1435);
  EXPECT_EQ(m.gains.k1, 2.0);
  EXPECT_EQ(b.gains.k1, 2.0);
  EXPECT_EQ(m.torque_limit, 1.0);
  EXPECT_EQ(b.torque_limit, 1.0);
  EXPECT_EQ(m.sigma, 0.2);
}

TEST(ControllerConfig, UnknownKeysAreRefusedWithASuggestion) {
  EXPECT_EQ(refusal("mrac: {gama_x: [1, 1]}\n"),
            "error: test.yaml: mrac.gama_x: unknown key (did you mean 'gamma_x'?)");
  EXPECT_NE(refusal("bogus: 1\n").find("error: test.yaml: bogus: unknown key"), std::string::npos);
  // The robot's numbers moved to the robot description: the old sections are refused.
  EXPECT_NE(refusal("robot: {mass: 1.6}\n").find("robot: unknown key"), std::string::npos);
  EXPECT_NE(refusal("limits: {torque: 1.0}\n").find("limits: unknown key"), std::string::npos);
  EXPECT_NE(refusal("velocity: {left_joint: wl}\n").find("velocity.left_joint: unknown key"),
            std::string::npos);
}

TEST(ControllerConfig, OutOfRangeValuesAreRefusedInOneShape) {
  EXPECT_EQ(refusal("controller: {rate_hz: 5}\n"),
            "error: test.yaml: controller.rate_hz: must be in [10, 1000] Hz, got 5");
  EXPECT_EQ(refusal("mrac: {bound_m: 1.5}\n"),
            "error: test.yaml: mrac.bound_m: must be in (0, 1], got 1.5");
  EXPECT_EQ(refusal("controller: {kind: pid}\n"),
            "error: test.yaml: controller.kind: must be one of mrac, model, got pid");
  EXPECT_NE(refusal("safety: {pose_timeout: 0}\n").find("safety.pose_timeout: must be in (0, 10]"),
            std::string::npos);
  EXPECT_NE(refusal("controller: {rate_hz: 20, status_rate_hz: 50}\n")
                .find("controller.status_rate_hz: must be at most rate_hz"),
            std::string::npos);
  EXPECT_NE(refusal("mrac: {k: [1, 2, 3]}\n").find("mrac.k"), std::string::npos);
  // Issue 13: a safety timeout past any sane value is one switched off: refused.
  EXPECT_EQ(refusal("safety: {partner_timeout: 1.0e308}\n"),
            "error: test.yaml: safety.partner_timeout: must be in (0, 10] s, got 1e+308");
  EXPECT_EQ(refusal("safety: {max_start_delay: 1.0e9}\n"),
            "error: test.yaml: safety.max_start_delay: must be in (0, 3600] s, got 1e+09");
}

TEST(ControllerConfig, PrintedConfigReadsBackToTheSameValues) {
  auto c = read("controller: {kind: model, rate_hz: 200}\nmrac: {gamma_m: [10, 1]}\n");
  const std::string yaml = duo::config::to_yaml(c);
  const AgentConfig back = read(yaml);
  EXPECT_EQ(duo::config::to_yaml(back), yaml);
  EXPECT_EQ(back.controller.kind, ControllerKind::kModel);
  EXPECT_EQ(back.controller.rate_hz, 200);
  EXPECT_EQ(back.mrac.gamma_m, Vec2(10, 1));
}

TEST(ControllerConfig, ShippedDefaultsFileEqualsTheBuiltInDefaults) {
  const auto file = duo::config::read_file<AgentConfig>(std::string(DUO_SOURCE_DIR) +
                                                        "/deploy/config/duo-controller.yaml");
  EXPECT_EQ(duo::config::to_yaml(file), duo::config::to_yaml(AgentConfig{}));
}

}  // namespace
}  // namespace duo::controller
