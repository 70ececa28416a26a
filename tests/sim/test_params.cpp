// The simulator's config (field lists read, refused, validated and printed by the config
// library) and the simulated robot built from the robot description.
#include <gtest/gtest.h>

#include "duo/common/config.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/sim/params.hpp"

namespace duo::sim {
namespace {

std::string refusal(const std::string& yaml) {
  try {
    config::read_text<SimConfig>(yaml, "duo-sim.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SimParamsTest, DefaultsAreThePapersTableI) {
  const SimConfig c;
  EXPECT_NO_THROW(config::validate(c, "defaults"));
  EXPECT_DOUBLE_EQ(c.physics.robot.rolling_resistance, 0.03);
  EXPECT_DOUBLE_EQ(c.physics.net.link_mass, 0.002);
  EXPECT_DOUBLE_EQ(c.physics.net.joint_damping, 1e-3);
  EXPECT_DOUBLE_EQ(c.physics.net.floor_friction, 0.2);
  EXPECT_DOUBLE_EQ(c.physics.objects.default_mass, 0.025);
  EXPECT_DOUBLE_EQ(c.physics.step, 0.001);
  EXPECT_DOUBLE_EQ(c.rates.pose, 100.0);
}

TEST(SimParamsTest, TheRobotIsTheDescriptionsWithTheSimsTyres) {
  RobotDescription d;
  d.mass = 2.0;
  d.left.servo_id = 7;
  RobotParams tyres;
  tyres.rolling_resistance = 0.05;
  const SimRobot r = make_sim_robot(d, tyres);
  EXPECT_DOUBLE_EQ(r.mass, 2.0);
  EXPECT_DOUBLE_EQ(r.inertia, 0.146);
  EXPECT_DOUBLE_EQ(r.wheel_radius, 0.033);
  EXPECT_DOUBLE_EQ(r.wheel_separation, 0.287);  // the TurtleBot3's own
  EXPECT_DOUBLE_EQ(r.com_offset, 0.02);
  EXPECT_DOUBLE_EQ(r.footprint_back, -0.205);
  EXPECT_DOUBLE_EQ(r.rolling_resistance, 0.05);
  EXPECT_DOUBLE_EQ(r.torque_constant, 3.0 / 2.3);
  EXPECT_EQ(r.left.id, 7);
  EXPECT_EQ(r.left.mounting, +1);
  EXPECT_EQ(r.right.id, 2);
  EXPECT_EQ(r.right.mounting, -1);  // mounted mirrored: the description's reverse
  d.inertia = 1e-4;                 // below m d^2: refused by the description's own rule
  EXPECT_THROW(make_sim_robot(d, tyres), config::ConfigError);
}

TEST(SimParamsTest, ReadsTheConfigFileOverTheDefaults) {
  const auto c = config::read_text<SimConfig>(
      "physics:\n  robot: {rolling_resistance: 0.04}\n  net: {link_mass: 0.004}\n"
      "  step: 0.002\nrates: {pose: 50}\n",
      "test.yaml");
  EXPECT_DOUBLE_EQ(c.physics.robot.rolling_resistance, 0.04);
  EXPECT_DOUBLE_EQ(c.physics.net.link_mass, 0.004);
  EXPECT_DOUBLE_EQ(c.physics.step, 0.002);
  EXPECT_DOUBLE_EQ(c.rates.pose, 50.0);
  EXPECT_DOUBLE_EQ(c.physics.robot.body_friction, 0.5);  // untouched default
}

TEST(SimParamsTest, RefusesUnknownKeysWithASuggestion) {
  EXPECT_EQ(refusal("physics: {net: {link_mas: 0.002}}"),
            "error: duo-sim.yaml: physics.net.link_mas: unknown key (did you mean 'link_mass'?)");
  EXPECT_EQ(refusal("rate: {pose: 10}"),
            "error: duo-sim.yaml: rate: unknown key (did you mean 'rates'?)");
  // The body is the robot description's now: the sim's config no longer takes it.
  EXPECT_EQ(refusal("physics: {robot: {mass: 1.43}}"),
            "error: duo-sim.yaml: physics.robot.mass: unknown key");
}

TEST(SimParamsTest, RefusesValuesOutOfTheirRange) {
  EXPECT_EQ(refusal("physics: {step: 0.05}"),
            "error: duo-sim.yaml: physics.step: must be in (0, 0.01] s, got 0.05");
  EXPECT_EQ(refusal("physics: {net: {link_length: -0.1}}"),
            "error: duo-sim.yaml: physics.net.link_length: must be in [0.01, 1] m, got -0.1");
  EXPECT_EQ(refusal("physics: {velocity_iterations: 0}"),
            "error: duo-sim.yaml: physics.velocity_iterations: must be >= 1, got 0");
}

TEST(SimParamsTest, RefusesARateFasterThanTheStep) {
  EXPECT_EQ(refusal("physics: {step: 0.01}\nrates: {pose: 200}"),
            "error: duo-sim.yaml: rates.pose: must be at most 1 / physics.step (100 Hz)");
  EXPECT_EQ(refusal("physics: {step: 0.01}\nrates: {pose: 100, objects: 10, trace: 100}"),
            "accepted");
}

TEST(SimParamsTest, TheLidarSectionReadsAndRefuses) {
  const LidarParams defaults;
  EXPECT_TRUE(defaults.enabled);
  EXPECT_DOUBLE_EQ(defaults.rpm, 300.0);  // 5 Hz, as the real LDS-01
  EXPECT_DOUBLE_EQ(defaults.range_noise, 0.01);
  EXPECT_DOUBLE_EQ(defaults.dropout, 0.0);
  const auto c = config::read_text<SimConfig>(
      "lidar: {enabled: false, rpm: 250, range_noise: 0.02, dropout: 0.1, seed: 7}", "test.yaml");
  EXPECT_FALSE(c.lidar.enabled);
  EXPECT_DOUBLE_EQ(c.lidar.rpm, 250.0);
  EXPECT_DOUBLE_EQ(c.lidar.range_noise, 0.02);
  EXPECT_DOUBLE_EQ(c.lidar.dropout, 0.1);
  EXPECT_EQ(c.lidar.seed, 7u);
  EXPECT_EQ(refusal("lidar: {dropout: 2}"),
            "error: duo-sim.yaml: lidar.dropout: must be in [0, 1], got 2");
  EXPECT_EQ(refusal("lidar: {rpm: 3000}"),
            "error: duo-sim.yaml: lidar.rpm: must be in [100, 600] rpm, got 3000");
  EXPECT_EQ(refusal("lidar: {range_nois: 0.01}"),
            "error: duo-sim.yaml: lidar.range_nois: unknown key (did you mean 'range_noise'?)");
}

TEST(SimParamsTest, ValidateAppliesTheSameRulesToParamsBuiltInCode) {
  SimParams p;
  p.robot.traction_friction = -1.0;
  try {
    config::validate(p, "code", "physics");
    FAIL() << "a negative friction was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "error: code: physics.robot.traction_friction: must be >= 0, got -1");
  }
}

TEST(SimParamsTest, ThePrintedConfigReadsBackToTheSameValues) {
  SimConfig c;
  c.physics.step = 0.002;
  c.physics.net.joint_damping = 0.005;
  c.rates.trace = 25;
  const std::string yaml = config::to_yaml(c);
  EXPECT_NE(yaml.find("  step: 0.002  # fixed physics step [s] (in (0, 0.01]; default 0.001)"),
            std::string::npos)
      << yaml;
  const auto back = config::read_text<SimConfig>(yaml, "printed");
  EXPECT_DOUBLE_EQ(back.physics.step, 0.002);
  EXPECT_DOUBLE_EQ(back.physics.net.joint_damping, 0.005);
  EXPECT_DOUBLE_EQ(back.rates.trace, 25.0);
  EXPECT_EQ(config::to_yaml(back), yaml);
}

}  // namespace
}  // namespace duo::sim
