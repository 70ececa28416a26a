// The strict YAML config of duo-controller, and the shipped defaults file.
#include <gtest/gtest.h>

#include "duo/controller/agent_config.hpp"

namespace duo::controller {
namespace {

TEST(ControllerConfig, ReadsEverySectionOverTheDefaults) {
  const auto c = load_agent_config(duo::config::load_section_text(R"(
controller: {kind: model, partner: bob, require_partner: false, rate_hz: 50}
robot: {mass: 1.6, com_offset: 0.0}
tracking: {k1: 2.0}
limits: {torque: 1.0}
mrac: {k: [5, 6], gamma_b: [100, 50], sigma: 0.2}
model: {velocity_feedback: [1, 2]}
safety: {pose_timeout: 0.2, hold_time: 1.0}
velocity: {source: joint_states, left_joint: wl, right_joint: wr}
)", "test.yaml"));
  EXPECT_EQ(c.controller, "model");
  EXPECT_EQ(c.partner, "bob");
  EXPECT_FALSE(c.require_partner);
  EXPECT_EQ(c.rate_hz, 50);
  EXPECT_EQ(c.mrac.model.mass, 1.6);
  EXPECT_EQ(c.model_based.model.mass, 1.6);
  EXPECT_EQ(c.model_based.model.com_offset, 0.0);
  EXPECT_EQ(c.mrac.gains.k1, 2.0);
  EXPECT_EQ(c.model_based.torque_limit, 1.0);
  EXPECT_EQ(c.mrac.k, Vec2(5, 6));
  EXPECT_EQ(c.mrac.gamma_b, Vec2(100, 50));
  EXPECT_EQ(c.mrac.sigma, 0.2);
  EXPECT_EQ(c.model_based.velocity_feedback, Vec2(1, 2));
  EXPECT_EQ(c.safety.pose_timeout, 0.2);
  EXPECT_EQ(c.velocity_source, "joint_states");
  EXPECT_EQ(c.left_joint, "wl");
}

TEST(ControllerConfig, UnknownKeysAreErrorsNamingTheKey) {
  try {
    load_agent_config(duo::config::load_section_text("mrac: {gama_x: [1, 1]}\n", "bad.yaml"));
    FAIL();
  } catch (const duo::config::ConfigError& e) {
    EXPECT_EQ(e.key_path(), "mrac.gama_x");
  }
  EXPECT_THROW(load_agent_config(duo::config::load_section_text("bogus: 1\n", "bad.yaml")),
               duo::config::ConfigError);
}

TEST(ControllerConfig, VectorsNeedTwoEntries) {
  EXPECT_THROW(load_agent_config(duo::config::load_section_text("mrac: {k: [1, 2, 3]}\n", "bad.yaml")),
               duo::config::ConfigError);
}

TEST(ControllerConfig, ShippedDefaultsFileEqualsTheBuiltInDefaults) {
  const auto file = load_agent_config(
      duo::config::load_section_file(std::string(DUO_SOURCE_DIR) + "/deploy/config/duo-controller.yaml"));
  const AgentConfig d;
  EXPECT_EQ(file.controller, d.controller);
  EXPECT_EQ(file.mrac.model, d.mrac.model);
  EXPECT_EQ(file.mrac.k, d.mrac.k);
  EXPECT_EQ(file.mrac.gamma_x, d.mrac.gamma_x);
  EXPECT_EQ(file.mrac.gamma_m, d.mrac.gamma_m);
  EXPECT_EQ(file.mrac.gamma_b, d.mrac.gamma_b);
  EXPECT_EQ(file.mrac.sigma, d.mrac.sigma);
  EXPECT_EQ(file.mrac.bound_x, d.mrac.bound_x);
  EXPECT_EQ(file.mrac.torque_limit, d.mrac.torque_limit);
  EXPECT_EQ(file.mrac.gains.k2, d.mrac.gains.k2);
  EXPECT_EQ(file.safety.partner_timeout, d.safety.partner_timeout);
  EXPECT_EQ(file.safety.tracking_error_max, d.safety.tracking_error_max);
  EXPECT_EQ(file.velocity_source, d.velocity_source);
  EXPECT_EQ(file.realtime_priority, d.realtime_priority);
}

}  // namespace
}  // namespace duo::controller
