// Contact counting: robot-obstacle, robot-robot and robot-object, for the demo's report.

#include <gtest/gtest.h>

#include "duo/sim/world.hpp"
#include "world_fixture.hpp"

namespace duo::sim {
namespace {

void drive_for(World& world, int steps, double v_left, double v_right) {
  for (int i = 0; i < steps; ++i) {
    test::hold_speed(world, Side::kLeft, v_left);
    test::hold_speed(world, Side::kRight, v_right);
    world.step();
  }
}

TEST(WorldContactsTest, NothingCountedInFreeDriving) {
  WorldSetup setup = test::open_room(6.0, 6.0);
  setup.start[0] = core::Pose2{1.0, 4.0, 0.0};
  setup.start[1] = core::Pose2{1.0, 2.0, 0.0};
  World world(setup, SimParams{});
  drive_for(world, 3000, 0.3, 0.3);
  const ContactCounts c = world.contacts();
  EXPECT_EQ(c.robot_robot + c.robot_obstacle + c.robot_object, 0u);
}

TEST(WorldContactsTest, CountsARobotDrivingIntoAnObstacle) {
  WorldSetup setup = test::open_room(6.0, 6.0);
  setup.grid.paint_box({3.0, 4.0}, {0.4, 1.0});
  setup.start[0] = core::Pose2{2.0, 4.0, 0.0};
  setup.start[1] = core::Pose2{1.0, 1.0, 0.0};
  World world(setup, SimParams{});
  drive_for(world, 4000, 0.3, 0.0);
  EXPECT_GE(world.contacts().robot_obstacle, 1u);
  // Stopped by the box: its front stays left of the box's face at x = 2.8.
  EXPECT_LT(world.robot(Side::kLeft).pose.x + 0.077, 2.8 + 0.005);
}

TEST(WorldContactsTest, CountsTheMapsBorderAsAnObstacle) {
  WorldSetup setup = test::open_room(3.0, 3.0);
  setup.start[0] = core::Pose2{1.5, 2.0, M_PI / 2};
  setup.start[1] = core::Pose2{1.5, 0.8, 0.0};
  World world(setup, SimParams{});
  drive_for(world, 5000, 0.3, 0.0);
  EXPECT_GE(world.contacts().robot_obstacle, 1u);
  EXPECT_LT(world.robot(Side::kLeft).pose.y, 3.0);
}

TEST(WorldContactsTest, CountsTheRobotsCollidingHeadOn) {
  WorldSetup setup = test::open_room(6.0, 6.0);
  setup.start[0] = core::Pose2{1.0, 3.0, 0.0};
  setup.start[1] = core::Pose2{3.0, 3.0, M_PI};
  World world(setup, SimParams{});
  drive_for(world, 5000, 0.3, 0.3);
  const ContactCounts c = world.contacts();
  EXPECT_GE(c.robot_robot, 1u);
  EXPECT_EQ(c.robot_obstacle + c.robot_object, 0u);
  // Front to front, no overlap beyond Box2D's slop.
  EXPECT_GT(world.robot(Side::kRight).pose.x - world.robot(Side::kLeft).pose.x, 2 * 0.077 - 0.003);
}

TEST(WorldContactsTest, CountsARobotPushingAnObject) {
  WorldSetup setup = test::open_room(6.0, 6.0);
  setup.start[0] = core::Pose2{1.0, 3.0, 0.0};
  setup.start[1] = core::Pose2{1.0, 1.0, 0.0};
  setup.objects.push_back(ObjectSetup{{1.5, 3.0}, 0.05, 0.025});
  World world(setup, SimParams{});
  drive_for(world, 5000, 0.3, 0.0);
  EXPECT_GE(world.contacts().robot_object, 1u);
  EXPECT_GT(world.objects()[0].position.x(), 2.0);  // pushed along
}

}  // namespace
}  // namespace duo::sim
