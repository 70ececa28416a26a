#include <gtest/gtest.h>

#include "duo/common/config.hpp"
#include "duo/sim/params.hpp"

namespace duo::sim {
namespace {

TEST(SimParamsTest, DefaultsAreThePapersTableI) {
  const SimParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.robot.mass, 1.43);
  EXPECT_DOUBLE_EQ(p.robot.inertia, 0.146);
  EXPECT_DOUBLE_EQ(p.robot.wheel_radius, 0.033);
  EXPECT_DOUBLE_EQ(p.robot.wheel_separation, 0.288);
  EXPECT_DOUBLE_EQ(p.robot.com_offset, 0.02);
  EXPECT_DOUBLE_EQ(p.net.link_mass, 0.002);
  EXPECT_DOUBLE_EQ(p.net.joint_damping, 1e-3);
  EXPECT_DOUBLE_EQ(p.net.floor_friction, 0.2);
  EXPECT_DOUBLE_EQ(p.objects.default_mass, 0.025);
  EXPECT_DOUBLE_EQ(p.step, 0.001);
}

TEST(SimParamsTest, ValidateNamesTheBadField) {
  SimParams p;
  p.robot.mass = -1.0;
  try {
    p.validate();
    FAIL() << "a negative mass was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot.mass"), std::string::npos);
  }
  SimParams q;
  q.step = 0.05;
  EXPECT_THROW(q.validate(), std::invalid_argument);
}

TEST(SimParamsTest, ReadsTheConfigSection) {
  auto doc = config::load_section_text("robot: {mass: 2.0}\nnet: {link_mass: 0.004}\nstep: 0.002\n",
                               "test.yaml");
  SimParams p;
  read_params(doc, p);
  EXPECT_DOUBLE_EQ(p.robot.mass, 2.0);
  EXPECT_DOUBLE_EQ(p.net.link_mass, 0.004);
  EXPECT_DOUBLE_EQ(p.step, 0.002);
  EXPECT_DOUBLE_EQ(p.robot.inertia, 0.146);  // untouched default
}

TEST(SimParamsTest, RefusesUnknownKeysAndBadValuesNamingThem) {
  auto misspelt = config::load_section_text("robot: {mas: 2.0}\n", "test.yaml");
  SimParams p;
  try {
    read_params(misspelt, p);
    FAIL() << "a misspelt key was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.mas"), std::string::npos) << e.what();
  }
  auto negative = config::load_section_text("net: {link_length: -0.1}\n", "test.yaml");
  EXPECT_THROW(read_params(negative, p), config::ConfigError);
}

}  // namespace
}  // namespace duo::sim
