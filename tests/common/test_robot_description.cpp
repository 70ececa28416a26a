// The one robot description: its defaults are the TurtleBot3 Waffle Pi, the shipped file says
// the same, and every rule refuses by key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "duo/common/config.hpp"
#include "duo/common/robot_description.hpp"

namespace {

using duo::RobotDescription;
using duo::config::ConfigError;

TEST(RobotDescription, DefaultsAreTheTurtleBot3WafflePiAndValid) {
  const RobotDescription r;
  EXPECT_NO_THROW(duo::config::validate(r, "built-in", "robot"));
  EXPECT_DOUBLE_EQ(r.wheel_radius, 0.033);
  EXPECT_DOUBLE_EQ(r.wheel_separation, 0.287);
  EXPECT_DOUBLE_EQ(r.half_track(), 0.1435);
  EXPECT_DOUBLE_EQ(r.mass, 1.43);
  EXPECT_DOUBLE_EQ(r.max_wheel_torque(), 3.0);
  EXPECT_EQ(r.left.servo_id, 1);
  EXPECT_EQ(r.right.servo_id, 2);
  EXPECT_TRUE(r.right.reverse);
}

TEST(RobotDescription, TheShippedFileIsTheBuiltInDefault) {
  const auto shipped =
      duo::load_robot_description(std::string(DUO_SOURCE_DIR) + "/deploy/config/robot.yaml");
  EXPECT_EQ(shipped, RobotDescription{});
}

TEST(RobotDescription, PrintedDescriptionReadsBack) {
  RobotDescription r;
  r.wheel_separation = 0.16;
  r.model = "turtlebot3_burger";
  const auto back = duo::config::read_text<RobotDescription>(duo::config::to_yaml(r, "robot"),
                                                             "printed", "robot");
  EXPECT_EQ(back, r);
}

std::string refusal(const std::string& yaml) {
  try {
    duo::config::read_text<RobotDescription>(yaml, "robot.yaml", "robot");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(RobotDescription, RulesAcrossFieldsNameTheKey) {
  EXPECT_EQ(refusal("robot: {inertia: 0.0001}"),
            "error: robot.yaml: robot.inertia: must exceed mass * com_offset^2 (it is about the "
            "axle, not the centre of mass)");
  EXPECT_EQ(refusal("robot: {wheel_separation: 0.5}"),
            "error: robot.yaml: robot.wheel_separation: must fit inside the footprint (at most 2 * "
            "footprint_half_width)");
  EXPECT_EQ(refusal("robot: {right: {servo_id: 1}}"),
            "error: robot.yaml: robot.right.servo_id: must differ from left.servo_id");
  EXPECT_EQ(refusal("robot: {torque_limit: 4}"),
            "error: robot.yaml: robot.torque_limit: must be at most torque_constant * max_current "
            "(3 N m)");
  EXPECT_EQ(refusal("robot: {mass: -1}"), "error: robot.yaml: robot.mass: must be > 0 kg, got -1");
  EXPECT_EQ(refusal("robot: {wheel_seperation: 0.2}"),
            "error: robot.yaml: robot.wheel_seperation: unknown key (did you mean "
            "'wheel_separation'?)");
}

}  // namespace
