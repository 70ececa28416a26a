// The emulated XM430's control table rules, without a bus.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "duo/dynamixel_emulation/emulated_servo.hpp"

namespace duo::hardware_bridge {
namespace {

namespace x = xm430;
using std::chrono::milliseconds;
using std::chrono::nanoseconds;

Bytes le(std::int32_t v, std::size_t n) { return le_bytes(static_cast<std::uint32_t>(v), n); }

class EmulatedServoTest : public ::testing::Test {
 protected:
  void torque_on_in_current_mode() {
    ASSERT_EQ(servo.write(x::kOperatingMode, le(0, 1), t), ErrorCode::kNone);
    ASSERT_EQ(servo.write(x::kGoalCurrent, le(0, 2), t), ErrorCode::kNone);
    ASSERT_EQ(servo.write(x::kTorqueEnable, le(1, 1), t), ErrorCode::kNone);
  }
  EmulatedServo servo{EmulatedServoOptions{.id = 1}};
  nanoseconds t{milliseconds(1000)};
};

TEST_F(EmulatedServoTest, StartsWithTheFactoryDefaults) {
  EXPECT_EQ(servo.table_value(x::kModelNumber, 2), 1030);
  EXPECT_EQ(servo.table_value(x::kReturnDelayTime, 1), 250);
  EXPECT_EQ(servo.table_value(x::kOperatingMode, 1), 3);
  EXPECT_EQ(servo.table_value(x::kCurrentLimit, 2), 1193);
  EXPECT_EQ(servo.status_return_level(), 2);
  EXPECT_EQ(servo.return_delay(), std::chrono::microseconds(500));
}

TEST_F(EmulatedServoTest, EepromIsWritableOnlyWithTorqueOff) {
  torque_on_in_current_mode();
  EXPECT_EQ(servo.write(x::kReturnDelayTime, le(0, 1), t), ErrorCode::kAccess);
  EXPECT_EQ(servo.write(x::kTorqueEnable, le(0, 1), t), ErrorCode::kNone);
  EXPECT_EQ(servo.write(x::kReturnDelayTime, le(0, 1), t), ErrorCode::kNone);
}

TEST_F(EmulatedServoTest, ReadOnlyFieldsRefuseWrites) {
  EXPECT_EQ(servo.write(x::kPresentPosition, le(5, 4), t), ErrorCode::kAccess);
  EXPECT_EQ(servo.write(x::kModelNumber, le(5, 2), t), ErrorCode::kAccess);
}

TEST_F(EmulatedServoTest, RangesAndPartialFieldsAreRefused) {
  EXPECT_EQ(servo.write(x::kOperatingMode, le(2, 1), t), ErrorCode::kDataRange);
  EXPECT_EQ(servo.write(x::kBusWatchdog, le(200, 1), t), ErrorCode::kDataRange);
  EXPECT_EQ(servo.write(x::kGoalCurrent, le(0, 1), t), ErrorCode::kDataLength);
  EXPECT_EQ(servo.write(x::kTableSize - 1, le(0, 2), t), ErrorCode::kDataRange);
}

TEST_F(EmulatedServoTest, GoalCurrentIsHeldToCurrentLimit) {
  ASSERT_EQ(servo.write(x::kCurrentLimit, le(500, 2), t), ErrorCode::kNone);
  EXPECT_EQ(servo.write(x::kGoalCurrent, le(501, 2), t), ErrorCode::kDataLimit);
  EXPECT_EQ(servo.write(x::kGoalCurrent, le(-500, 2), t), ErrorCode::kNone);
}

TEST_F(EmulatedServoTest, AModeChangeSetsGoalCurrentToCurrentLimit) {
  ASSERT_EQ(servo.write(x::kOperatingMode, le(0, 1), t), ErrorCode::kNone);
  EXPECT_EQ(servo.table_value(x::kGoalCurrent, 2), 1193);
}

TEST_F(EmulatedServoTest, TorqueFollowsGoalCurrentThroughTheTorqueConstant) {
  torque_on_in_current_mode();
  ASSERT_EQ(servo.write(x::kGoalCurrent, le(200, 2), t), ErrorCode::kNone);
  EXPECT_NEAR(servo.output_torque(t), 200 * x::kCurrentUnitA * x::kTorqueConstantNmPerA, 1e-12);
  EXPECT_EQ(servo.table_value(x::kPresentCurrent, 2), 200);
}

// The DC motor behind the current loop (SpeedTorqueLine): the datasheet's line from 3.0 N m at
// stall to none at 77 rev/min, both at 12 V.
constexpr double kNoLoad = x::kNoLoadSpeedRadPerS;
const std::int32_t kStallUnits = std::lround(x::kStallCurrentA / x::kCurrentUnitA);

TEST_F(EmulatedServoTest, AtSpeedTheSupplyHoldsTheCurrentToTheSpeedTorqueLine) {
  torque_on_in_current_mode();
  ASSERT_EQ(servo.write(x::kGoalCurrent, le(kStallUnits, 2), t), ErrorCode::kNone);
  EXPECT_NEAR(servo.output_torque(t), x::kStallTorqueNm, 0.01);  // at rest: all of it
  EXPECT_EQ(servo.table_value(x::kPresentPwm, 2), x::kFullPwm);
  servo.set_shaft_state({0, kNoLoad / 2});
  EXPECT_NEAR(servo.output_torque(t), x::kStallTorqueNm / 2, 0.01);
  EXPECT_NEAR(servo.table_value(x::kPresentCurrent, 2), kStallUnits / 2, 1);
  // A small goal is what the current loop delivers while the voltage suffices.
  ASSERT_EQ(servo.write(x::kGoalCurrent, le(100, 2), t), ErrorCode::kNone);
  EXPECT_NEAR(servo.output_torque(t), 100 * x::kCurrentUnitA * x::kTorqueConstantNmPerA, 1e-12);
  EXPECT_EQ(servo.table_value(x::kPresentCurrent, 2), 100);
  // Backwards against the motion the supply and the back EMF add up: braking gets the goal.
  ASSERT_EQ(servo.write(x::kGoalCurrent, le(-kStallUnits, 2), t), ErrorCode::kNone);
  EXPECT_NEAR(servo.output_torque(t), -x::kStallTorqueNm, 0.01);
}

TEST_F(EmulatedServoTest, PastTheNoLoadSpeedAForwardGoalBrakes) {
  torque_on_in_current_mode();
  ASSERT_EQ(servo.write(x::kGoalCurrent, le(kStallUnits, 2), t), ErrorCode::kNone);
  servo.set_shaft_state({0, 1.2 * kNoLoad});
  EXPECT_NEAR(servo.output_torque(t), -0.2 * x::kStallTorqueNm, 0.01);
}

//! The shaft speed a servo reaches from rest on a 0.01 kg m^2 inertia with `damping`
//! [N m s/rad] after `seconds` (in 1 ms steps, each far below the motor's 27 ms time constant
//! there); never past the no-load speed on the way.
double speed_after(EmulatedServo& servo, std::int32_t goal, double seconds, double damping = 0.0) {
  nanoseconds now{milliseconds(1000)};
  EXPECT_EQ(servo.write(x::kOperatingMode, le(0, 1), now), ErrorCode::kNone);
  EXPECT_EQ(servo.write(x::kTorqueEnable, le(1, 1), now), ErrorCode::kNone);
  EXPECT_EQ(servo.write(x::kGoalCurrent, le(goal, 2), now), ErrorCode::kNone);
  servo.set_motor_model(std::make_unique<InertiaMotorModel>(0.01, damping));
  double fastest = 0;
  for (int ms = 0; ms < seconds * 1000; ++ms) {
    now += milliseconds(1);
    (void)servo.output_torque(now);
    fastest = std::max(fastest, servo.shaft_state().velocity);
  }
  EXPECT_LE(fastest, kNoLoad * 1.001);
  return servo.shaft_state().velocity;
}

TEST(EmulatedServoMotor, FullCurrentReachesTheNoLoadSpeedAndNoMore) {
  // 0.5 N m on a bare shaft would spin it up without end; the motor stops at 77 rev/min.
  EmulatedServo servo{EmulatedServoOptions{.id = 1}};
  EXPECT_NEAR(speed_after(servo, 1193 /* the Current Limit */, 2.0), kNoLoad, 0.01);
}

TEST(EmulatedServoMotor, AgainstADampingLoadTheShaftSettlesOnTheLine) {
  // A damping that takes half the stall torque at half the no-load speed: the line and the
  // load cross there.
  EmulatedServo servo{EmulatedServoOptions{.id = 1}};
  EXPECT_NEAR(speed_after(servo, kStallUnits, 2.0, x::kStallTorqueNm / kNoLoad), kNoLoad / 2, 0.01);
}

TEST(EmulatedServoMotor, ALowerSupplyOrPwmLimitLowersTheTopSpeed) {
  EmulatedServo low{EmulatedServoOptions{.id = 1, .input_voltage = 11.1}};
  EXPECT_NEAR(speed_after(low, 1193, 2.0), kNoLoad * 11.1 / 12.0, 0.01);
  EmulatedServo limited{EmulatedServoOptions{.id = 1}};
  ASSERT_EQ(limited.write(x::kPwmLimit, le(442, 2), nanoseconds(0)), ErrorCode::kNone);
  EXPECT_NEAR(speed_after(limited, 1193, 2.0), kNoLoad * 442 / 885, 0.01);
}

TEST(SpeedTorqueLine, RefusesANonPositiveValue) {
  SpeedTorqueLine line;
  EXPECT_NO_THROW(line.validate());
  line.no_load_speed = 0;
  EXPECT_THROW(line.validate(), std::invalid_argument);
  EXPECT_THROW(EmulatedServo(EmulatedServoOptions{.motor = {.stall_current = -1}}),
               std::invalid_argument);
}

TEST_F(EmulatedServoTest, ReverseDriveModeTurnsTheOtherWay) {
  ASSERT_EQ(servo.write(x::kDriveMode, le(1, 1), t), ErrorCode::kNone);
  torque_on_in_current_mode();
  ASSERT_EQ(servo.write(x::kGoalCurrent, le(100, 2), t), ErrorCode::kNone);
  EXPECT_LT(servo.output_torque(t), 0.0);
  servo.set_shaft_state({-std::numbers::pi, -1.0});
  (void)servo.output_torque(t);
  EXPECT_EQ(servo.table_value(x::kPresentPosition, 4), 2048);
  EXPECT_GT(servo.table_value(x::kPresentVelocity, 4), 0);
}

TEST_F(EmulatedServoTest, NoTorqueWithTorqueOffOrOutsideCurrentMode) {
  ASSERT_EQ(servo.write(x::kTorqueEnable, le(1, 1), t), ErrorCode::kNone);  // position mode
  EXPECT_EQ(servo.output_torque(t), 0.0);
}

TEST_F(EmulatedServoTest, BusWatchdogTripsStopsAndRefusesGoalsUntilCleared) {
  torque_on_in_current_mode();
  ASSERT_EQ(servo.write(x::kBusWatchdog, le(5, 1), t), ErrorCode::kNone);  // 100 ms
  ASSERT_EQ(servo.write(x::kGoalCurrent, le(300, 2), t), ErrorCode::kNone);
  servo.note_instruction(t);
  EXPECT_GT(servo.output_torque(t + milliseconds(99)), 0.0);
  EXPECT_FALSE(servo.watchdog_tripped());
  EXPECT_EQ(servo.output_torque(t + milliseconds(101)), 0.0);
  EXPECT_TRUE(servo.watchdog_tripped());
  const auto later = t + milliseconds(150);
  EXPECT_EQ(servo.write(x::kGoalCurrent, le(10, 2), later), ErrorCode::kDataRange);
  EXPECT_EQ(servo.write(x::kBusWatchdog, le(5, 1), later), ErrorCode::kDataRange);
  EXPECT_EQ(servo.write(x::kBusWatchdog, le(0, 1), later), ErrorCode::kNone);
  EXPECT_EQ(servo.write(x::kBusWatchdog, le(5, 1), later), ErrorCode::kNone);
  EXPECT_EQ(servo.write(x::kGoalCurrent, le(10, 2), later), ErrorCode::kNone);
  EXPECT_GT(servo.output_torque(later), 0.0);
}

TEST_F(EmulatedServoTest, AShutdownErrorSwitchesTorqueOffUntilReboot) {
  torque_on_in_current_mode();
  servo.inject_hardware_error(x::kOverloadError);
  EXPECT_EQ(servo.table_value(x::kTorqueEnable, 1), 0);
  EXPECT_TRUE(servo.status_error().alert);
  EXPECT_EQ(servo.write(x::kTorqueEnable, le(1, 1), t), ErrorCode::kResultFail);
  servo.reboot(t);
  EXPECT_FALSE(servo.status_error().alert);
  EXPECT_EQ(servo.table_value(x::kHardwareErrorStatus, 1), 0);
  EXPECT_EQ(servo.write(x::kTorqueEnable, le(1, 1), t), ErrorCode::kNone);
}

TEST_F(EmulatedServoTest, PositionIsAWrapping32BitCounter) {
  const double ticks_per_rad = x::kPositionUnitsPerRev / (2 * std::numbers::pi);
  servo.set_shaft_state({2147483647.0 / ticks_per_rad, 0});
  (void)servo.output_torque(t);
  EXPECT_EQ(servo.table_value(x::kPresentPosition, 4), 2147483647);
  servo.set_shaft_state({2147483649.0 / ticks_per_rad, 0});
  (void)servo.output_torque(t);
  EXPECT_EQ(servo.table_value(x::kPresentPosition, 4), -2147483647);
}

TEST(InertiaMotorModel, IntegratesTorqueIntoMotion) {
  InertiaMotorModel model(0.01, 0.0);
  model.advance(0.0, milliseconds(0));
  const auto s = model.advance(0.02, milliseconds(1000));  // a = 2 rad/s², 1 s
  EXPECT_NEAR(s.velocity, 2.0, 1e-12);
  EXPECT_NEAR(s.angle, 1.0, 1e-12);
}

TEST(InertiaMotorModel, DampingSettlesAtTorqueOverDamping) {
  InertiaMotorModel model(0.001, 0.01);
  model.advance(0.0, milliseconds(0));
  const auto s = model.advance(0.05, milliseconds(5000));
  EXPECT_NEAR(s.velocity, 5.0, 1e-9);
  EXPECT_THROW(InertiaMotorModel(0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace duo::hardware_bridge
