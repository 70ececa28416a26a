// duo-controller's conversions between DDS messages and the library's types.
#include <gtest/gtest.h>

#include <cmath>

#include "messages.hpp"

namespace duo::controller::app {
namespace {

TEST(ControllerMessages, PoseYawComesFromTheQuaternion) {
  geometry_msgs::msg::PoseStamped m;
  m.pose().position().x(1.5);
  m.pose().position().y(-0.5);
  const double yaw = 2.5;
  m.pose().orientation().z(std::sin(yaw / 2));
  m.pose().orientation().w(std::cos(yaw / 2));
  const Vec3 q = to_pose(m);
  EXPECT_DOUBLE_EQ(q.x(), 1.5);
  EXPECT_DOUBLE_EQ(q.y(), -0.5);
  EXPECT_NEAR(q.z(), yaw, 1e-12);
}

TEST(ControllerMessages, VelocityFromOdometryTwist) {
  nav_msgs::msg::Odometry m;
  m.twist().twist().linear().x(0.2);
  m.twist().twist().angular().z(-0.4);
  EXPECT_EQ(to_velocity(m), Vec2(0.2, -0.4));
}

TEST(ControllerMessages, VelocityFromWheelSpeedsByName) {
  sensor_msgs::msg::JointState m;
  m.name({"right_wheel", "left_wheel"});
  m.velocity({10.0, 6.0});
  const duo::RobotDescription robot;  // joints left_wheel, right_wheel
  const auto v = to_velocity(m, robot);
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->x(), robot.wheel_radius * 8.0, 1e-12);
  EXPECT_NEAR(v->y(), robot.wheel_radius * 4.0 / robot.wheel_separation, 1e-12);
  m.name({"right_wheel", "caster"});
  EXPECT_FALSE(to_velocity(m, robot));
}

TEST(ControllerMessages, PlanKeepsRobotsStartAndPoints) {
  duo_msgs::msg::DuoPlan m;
  m.plan_id(9);
  m.left_robot("left");
  m.right_robot("right");
  m.start_time().sec(100);
  m.start_time().nanosec(500000000);
  duo_msgs::msg::TrajectoryPoint p;
  p.t(0.2);
  p.x(1.0);
  p.y(2.0);
  p.phi(0.3);
  m.left().push_back(p);
  m.right().push_back(p);
  const AgentPlan a = to_agent_plan(m);
  EXPECT_EQ(a.plan_id, 9u);
  EXPECT_DOUBLE_EQ(a.start_time, 100.5);
  ASSERT_EQ(a.left.size(), 1u);
  EXPECT_DOUBLE_EQ(a.left[0].phi, 0.3);
  EXPECT_EQ(a.right_robot, "right");
}

TEST(ControllerMessages, StatusCarriesTheAdaptedParametersRowMajor) {
  AgentStatus s;
  s.state = AgentState::kTracking;
  s.reason = "ok";
  s.controller = "mrac";
  AdaptiveState a;
  a.delta_x << 1, 2, 3, 4;
  a.delta_m << 5, 6, 7, 8;
  a.payload_mass = 0.2;
  a.drag_force = 0.9;
  s.adaptive = a;
  duo::common::LoopStats loop;
  loop.rate_hz = 100;
  loop.cycles = 42;
  const auto m = to_message(s, "left", loop);
  EXPECT_EQ(m.state(), "tracking");
  EXPECT_EQ(m.robot(), "left");
  EXPECT_EQ(m.delta_x(), (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(m.delta_m(), (std::vector<double>{5, 6, 7, 8}));
  EXPECT_DOUBLE_EQ(m.payload_mass_estimate(), 0.2);
  EXPECT_DOUBLE_EQ(m.drag_force_estimate(), 0.9);
  EXPECT_EQ(m.loop().cycles(), 42u);
  s.adaptive.reset();
  EXPECT_TRUE(to_message(s, "left", loop).delta_x().empty());  // "model": empty
}

TEST(ControllerMessages, AReasonIsCutToWhatTheBoundedStatusHasRoomFor) {
  AgentStatus s;
  s.reason = std::string(5000, 'r');
  const std::string sent = to_message(s, "left", {}).reason();
  EXPECT_EQ(sent.size(), kMaxReasonChars + 3);
  EXPECT_EQ(sent.substr(kMaxReasonChars), "...");
  s.reason = "plan 7 not started";
  EXPECT_EQ(to_message(s, "left", {}).reason(), s.reason);
}

TEST(ControllerMessages, PartnerStateIsParsedAndAnUnknownOneTakenAsStopped) {
  duo_msgs::msg::ControllerStatus m;
  m.state("holding");
  m.reason("past the end");
  m.plan_id(12);
  const PartnerStatus known = to_partner_status(m);
  EXPECT_TRUE(known.known);
  EXPECT_EQ(known.report.state, AgentState::kHolding);
  EXPECT_EQ(known.report.plan_id, 12u);
  EXPECT_EQ(known.report.reason, "past the end");
  // Not "stop from ..." nor "partner ...": the agent does not take it for an echo of its own.
  m.state("paused");
  const PartnerStatus unknown = to_partner_status(m);
  EXPECT_FALSE(unknown.known);
  EXPECT_EQ(unknown.report.state, AgentState::kStopped);
  EXPECT_EQ(unknown.report.plan_id, 12u);
  EXPECT_EQ(unknown.report.reason, "unknown state 'paused': past the end");
}

}  // namespace
}  // namespace duo::controller::app
