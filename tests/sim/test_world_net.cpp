// The net: its layout, that it never stretches, that it carries what it sweeps up.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "duo/sim/world.hpp"
#include "world_fixture.hpp"

namespace duo::sim {
namespace {

double chain_length(const std::vector<core::Vec2>& points) {
  double sum = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) sum += (points[i] - points[i - 1]).norm();
  return sum;
}

TEST(WorldNetTest, HasTheLinksTheNetLengthNeedsAttachedToBothBacks) {
  WorldSetup setup = test::open_room(6.0, 4.0);
  setup.start[0] = core::Pose2{1.0, 2.3, 0.0};
  setup.start[1] = core::Pose2{1.0, 1.7, 0.0};
  setup.net_length = 1.45;
  World world(setup, SimParams{});
  EXPECT_EQ(world.net_links(), 15);  // round(1.45 / 0.1)
  EXPECT_NEAR(world.net_link_length(), 1.45 / 15, 1e-12);
  const auto points = world.net_points();
  ASSERT_EQ(points.size(), 16u);
  EXPECT_NEAR((points.front() - core::Vec2(1.0 - 0.205, 2.3)).norm(), 0.0, 1e-5);
  EXPECT_NEAR((points.back() - core::Vec2(1.0 - 0.205, 1.7)).norm(), 0.0, 1e-5);
  EXPECT_NEAR(chain_length(points), 1.45, 1e-4);
  for (const auto& p : points) EXPECT_LE(p.x(), 1.0 - 0.205 + 1e-6);  // folded behind
}

TEST(WorldNetTest, NeverStretchesBeyondItsLengthWhenTheRobotsPullApart) {
  WorldSetup setup = test::open_room(8.0, 8.0);
  // Back to back, then both drive away hard: a tug of war on the net.
  setup.start[0] = core::Pose2{4.0, 4.3, M_PI / 2};
  setup.start[1] = core::Pose2{4.0, 3.7, -M_PI / 2};
  setup.net_length = 1.0;
  World world(setup, SimParams{});
  world.set_wheel_torques(Side::kLeft, 0.3, 0.3);
  world.set_wheel_torques(Side::kRight, 0.3, 0.3);
  double max_anchor = 0.0;
  double max_gap = 0.0;
  for (int i = 0; i < 3000; ++i) {
    world.step();
    max_anchor =
        std::max(max_anchor, (world.anchor(Side::kLeft) - world.anchor(Side::kRight)).norm());
    const auto points = world.net_points();
    for (std::size_t k = 1; k < points.size(); ++k) {
      max_gap = std::max(max_gap, (points[k] - points[k - 1]).norm() - world.net_link_length());
    }
  }
  // Taut: the anchors reached the net's length, and no more than a link's slack beyond it.
  EXPECT_GT(max_anchor, 0.98);
  EXPECT_LE(max_anchor, 1.0 + 0.01);
  EXPECT_LT(max_gap, 0.005);
  // Held by the net, both robots have stopped pulling apart.
  EXPECT_LT(std::abs(world.robot(Side::kLeft).v), 0.02);
}

TEST(WorldNetTest, ACubeInTheNetsPathIsCarriedAlong) {
  WorldSetup setup = test::open_room(6.0, 4.0);
  setup.start[0] = core::Pose2{1.0, 2.3, 0.0};
  setup.start[1] = core::Pose2{1.0, 1.7, 0.0};
  setup.net_length = 1.0;
  setup.objects.push_back(ObjectSetup{{1.8, 2.0}, 0.05, 0.025});
  setup.objects.push_back(ObjectSetup{{1.8, 3.5}, 0.05, 0.025});  // off the path: stays
  World world(setup, SimParams{});
  ASSERT_FALSE(world.objects()[0].in_net);
  for (int i = 0; i < 12000; ++i) {  // 12 s at 0.2 m/s: 2.4 m
    test::hold_speed(world, Side::kLeft, 0.2);
    test::hold_speed(world, Side::kRight, 0.2);
    world.step();
  }
  const auto objects = world.objects();
  EXPECT_TRUE(objects[0].in_net);
  // Carried: it moved with the duo and now trails it inside the net.
  EXPECT_GT(objects[0].position.x(), 2.5);
  EXPECT_LT(objects[0].position.x(), world.robot(Side::kLeft).pose.x);
  EXPECT_FALSE(objects[1].in_net);
  EXPECT_NEAR(objects[1].position.x(), 1.8, 1e-6);
  EXPECT_EQ(world.contacts().robot_object, 0u);  // the robots passed either side of it
}

TEST(WorldNetTest, GatheredCubesStayInTheNetThroughATurn) {
  WorldSetup setup = test::open_room(8.0, 8.0);
  setup.start[0] = core::Pose2{1.0, 2.3, 0.0};
  setup.start[1] = core::Pose2{1.0, 1.7, 0.0};
  setup.net_length = 1.45;
  for (double x : {1.8, 2.2, 2.6}) setup.objects.push_back(ObjectSetup{{x, 2.0}, 0.05, 0.025});
  setup.objects.push_back(ObjectSetup{{2.4, 2.1}, 0.05, 0.05});  // a heavier one, off-centre
  World world(setup, SimParams{});
  // 12 s straight at 0.2 m/s, then a quarter turn to the left about a point 1 m left of the
  // duo's middle (the left robot on the inside: 0.7 m radius, the right one 1.3 m).
  const double omega = 0.2 / 1.0;
  for (int i = 0; i < 12000; ++i) {
    test::hold_speed(world, Side::kLeft, 0.2);
    test::hold_speed(world, Side::kRight, 0.2);
    world.step();
  }
  for (int i = 0; i < static_cast<int>(M_PI / 2 / omega * 1000); ++i) {
    test::hold_speed(world, Side::kLeft, omega * 0.7, omega);
    test::hold_speed(world, Side::kRight, omega * 1.3, omega);
    world.step();
  }
  EXPECT_NEAR(world.robot(Side::kLeft).pose.phi, M_PI / 2, 0.2);
  for (const auto& o : world.objects()) {
    EXPECT_TRUE(o.in_net) << o.position.transpose();
  }
  EXPECT_EQ(world.contacts().robot_object, 0u);
  EXPECT_EQ(world.contacts().robot_robot, 0u);
}

TEST(WorldNetTest, RefusesANetShorterThanTheRobotsStartApart) {
  WorldSetup setup = test::open_room(6.0, 4.0);
  setup.start[0] = core::Pose2{1.0, 3.0, 0.0};
  setup.start[1] = core::Pose2{1.0, 1.0, 0.0};
  setup.net_length = 1.0;
  EXPECT_THROW(World(setup, SimParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace duo::sim
