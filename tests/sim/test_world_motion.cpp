// The robots' dynamics: traction, the no-side-slip constraint, rolling resistance, wheels.

#include <gtest/gtest.h>

#include <cmath>

#include "duo/sim/world.hpp"
#include "world_fixture.hpp"

namespace duo::sim {
namespace {

constexpr double kG = 9.81;

class WorldMotionTest : public ::testing::Test {
 protected:
  // One robot in the middle of a 10 x 10 m room heading +x, the other parked far away.
  WorldMotionTest() {
    setup_ = test::open_room(10.0, 10.0);
    setup_.start[0] = core::Pose2{3.0, 5.0, 0.0};
    setup_.start[1] = core::Pose2{3.0, 1.0, 0.0};
  }
  void run(World& world, double seconds) {
    const auto n = static_cast<int>(std::lround(seconds / world.step_size()));
    for (int i = 0; i < n; ++i) world.step();
  }
  WorldSetup setup_;
  SimParams params_;
};

TEST_F(WorldMotionTest, EqualTorquesDriveStraightWithTheModelsAcceleration) {
  World world(setup_, params_);
  const double tau = 0.01;  // N m per wheel
  world.set_wheel_torques(Side::kLeft, tau, tau);
  run(world, 2.0);
  const RobotState s = world.robot(Side::kLeft);
  const SimRobot& rp = world.sim_robot();
  // m a = 2 tau / r - C_rr m g (both wheels' rolling resistance)
  const double a = (2 * tau / rp.wheel_radius - rp.rolling_resistance * rp.mass * kG) / rp.mass;
  ASSERT_GT(a, 0.0);
  EXPECT_NEAR(s.pose.x - 3.0, 0.5 * a * 2.0 * 2.0, 0.01 * 0.5 * a * 4.0);
  EXPECT_NEAR(s.v, a * 2.0, 0.01 * a * 2.0);
  EXPECT_NEAR(s.pose.y, 5.0, 1e-4);
  EXPECT_NEAR(s.pose.phi, 0.0, 1e-4);
  EXPECT_NEAR(s.lateral_v, 0.0, 1e-4);
}

TEST_F(WorldMotionTest, OppositeTorquesSpinInPlaceAtTheModelsRate) {
  World world(setup_, params_);
  const double tau = 0.02;
  world.set_wheel_torques(Side::kLeft, -tau, tau);  // right wheel forward: turn left
  run(world, 1.0);
  const RobotState s = world.robot(Side::kLeft);
  const SimRobot& rp = world.sim_robot();
  const double R = rp.wheel_separation / 2;
  // J dw/dt = 2 R tau / r - R C_rr m g, J about the axle midpoint (Eq. 13's M33).
  const double alpha =
      (2 * R * tau / rp.wheel_radius - R * rp.rolling_resistance * rp.mass * kG) / rp.inertia;
  ASSERT_GT(alpha, 0.0);
  EXPECT_NEAR(s.omega, alpha * 1.0, 0.02 * alpha);
  EXPECT_NEAR(s.pose.phi, 0.5 * alpha, 0.02 * 0.5 * alpha);
  EXPECT_LT((s.pose.position() - core::Vec2(3.0, 5.0)).norm(), 0.005);
  // The wheels turn opposite ways at (v -+ w R) / r. The CoM offset d makes the axle creep
  // forward a little (d w^2 of Eq. 17, which the saturated rolling resistance cannot hold).
  EXPECT_LT(std::abs(s.v), 0.01);
  EXPECT_NEAR(s.wheels[0].velocity, (s.v - s.omega * R) / rp.wheel_radius, 1e-6);
  EXPECT_NEAR(s.wheels[1].velocity, (s.v + s.omega * R) / rp.wheel_radius, 1e-6);
  EXPECT_LT(s.wheels[0].velocity, 0.0);
  EXPECT_GT(s.wheels[1].velocity, 0.0);
}

TEST_F(WorldMotionTest, WithNoTorqueItCoastsToAStopAsRollingResistancePredicts) {
  World world(setup_, params_);
  world.set_wheel_torques(Side::kLeft, 0.01, 0.01);
  run(world, 1.0);
  const double v0 = world.robot(Side::kLeft).v;
  ASSERT_GT(v0, 0.1);
  world.set_wheel_torques(Side::kLeft, 0.0, 0.0);
  const double decel = params_.robot.rolling_resistance * kG;
  const double t_stop = v0 / decel;
  run(world, 0.95 * t_stop);
  EXPECT_GT(world.robot(Side::kLeft).v, 0.0);
  run(world, 0.1 * t_stop);
  const double x_stopped = world.robot(Side::kLeft).pose.x;
  EXPECT_NEAR(world.robot(Side::kLeft).v, 0.0, 1e-5);
  run(world, 1.0);  // and it stays stopped
  EXPECT_NEAR(world.robot(Side::kLeft).pose.x, x_stopped, 1e-6);
}

TEST_F(WorldMotionTest, WheelAnglesIntegrateTheDistanceRolled) {
  World world(setup_, params_);
  world.set_wheel_torques(Side::kLeft, 0.01, 0.01);
  run(world, 1.5);
  const RobotState s = world.robot(Side::kLeft);
  const double rolled = s.pose.x - 3.0;
  for (int i = 0; i < 2; ++i) {
    const double r = world.sim_robot().wheel_radius;
    EXPECT_NEAR(s.wheels[i].angle, rolled / r, 1e-3 * rolled / 0.033);
    EXPECT_NEAR(s.wheels[i].velocity, s.v / r, 1e-3);
    EXPECT_DOUBLE_EQ(s.wheels[i].torque, 0.01);
  }
}

TEST_F(WorldMotionTest, TractionLimitsTheForceAWheelCanPutDown) {
  World world(setup_, params_);
  world.set_wheel_torques(Side::kLeft, 3.0, 3.0);  // the XM430's stall torque: far past grip
  run(world, 0.5);
  const SimRobot& rp = world.sim_robot();
  const double a_max = (rp.traction_friction - rp.rolling_resistance) * kG;
  EXPECT_NEAR(world.robot(Side::kLeft).v, a_max * 0.5, 0.01 * a_max * 0.5);
}

TEST_F(WorldMotionTest, NoSideSlipWhenDrivingACurve) {
  World world(setup_, params_);
  for (int i = 0; i < 4000; ++i) {
    test::hold_speed(world, Side::kLeft, 0.2, 0.5);
    world.step();
    ASSERT_LT(std::abs(world.robot(Side::kLeft).lateral_v), 1e-3) << "step " << i;
  }
  const RobotState s = world.robot(Side::kLeft);
  EXPECT_NEAR(s.v, 0.2, 0.02);  // a P loop's steady error
  EXPECT_NEAR(s.omega, 0.5, 0.05);
}

TEST_F(WorldMotionTest, RefusesANonFiniteTorque) {
  World world(setup_, params_);
  EXPECT_THROW(world.set_wheel_torques(Side::kRight, std::nan(""), 0.0), std::invalid_argument);
}

TEST_F(WorldMotionTest, TimeAdvancesByTheFixedStep) {
  World world(setup_, params_);
  run(world, 0.25);
  EXPECT_EQ(world.steps(), 250u);
  EXPECT_DOUBLE_EQ(world.time(), 0.25);
}

}  // namespace
}  // namespace duo::sim
