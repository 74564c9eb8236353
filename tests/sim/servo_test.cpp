#include "evogait/sim/servo.h"

#include <gtest/gtest.h>

namespace evogait::sim {
namespace {

// A knee-like joint: limits +-1 rad, 6.4 rad/s velocity limit, 3.0 N·m continuous, a motor with
// 7.8 N·m stall torque (ideal gearbox) and a 6.4 rad/s no-load speed.
constexpr ActuatorLimits kLimits{-1.0, 1.0, 6.4, 3.0, 7.8, 6.4};

ServoOptions Servo(double efficiency = 0.7) {
  ServoOptions s;
  s.gearbox_efficiency = efficiency;
  return s;
}

// The servo command is proportional to the error and capped at the joint's speed.
TEST(Servo, VelocityCommandIsCapped) {
  EXPECT_DOUBLE_EQ(ServoVelocityCommand(0.1, 0.0, 10.0, kLimits), 1.0);
  EXPECT_DOUBLE_EQ(ServoVelocityCommand(1.0, 0.0, 10.0, kLimits), 6.4);
  EXPECT_DOUBLE_EQ(ServoVelocityCommand(-1.0, 0.0, 10.0, kLimits), -6.4);
  EXPECT_DOUBLE_EQ(ClipToLimits(1.5, kLimits), 1.0);
  EXPECT_DOUBLE_EQ(ClipToLimits(-0.5, kLimits), -0.5);
}

// At rest the continuous limit binds (7.8 x 0.7 = 5.46 N·m stall is above 3.0).
TEST(Servo, AtRestTheContinuousLimitBinds) {
  const TorqueRange t = ServoTorqueRange(kLimits, Servo(), 0.0);
  EXPECT_DOUBLE_EQ(t.lower_n_m, -3.0);
  EXPECT_DOUBLE_EQ(t.upper_n_m, 3.0);
}

// At half the no-load speed the motor gives 5.46 x 0.5 = 2.73 N·m forwards, and still the full
// continuous 3.0 N·m braking (5.46 x 1.5 = 8.19 is above it).
TEST(Servo, TorqueFallsLinearlyWithSpeed) {
  const TorqueRange half = ServoTorqueRange(kLimits, Servo(), 3.2);
  EXPECT_NEAR(half.upper_n_m, 2.73, 1e-12);
  EXPECT_NEAR(half.lower_n_m, -3.0, 1e-12);
  const TorqueRange backwards = ServoTorqueRange(kLimits, Servo(), -3.2);
  EXPECT_NEAR(backwards.upper_n_m, 3.0, 1e-12);
  EXPECT_NEAR(backwards.lower_n_m, -2.73, 1e-12);
  const TorqueRange no_load = ServoTorqueRange(kLimits, Servo(), 6.4);
  EXPECT_NEAR(no_load.upper_n_m, 0.0, 1e-12);
  EXPECT_NEAR(no_load.lower_n_m, -3.0, 1e-12);
  // The efficiency scales the stall torque: at 0.35, 3.2 rad/s leaves 7.8 x 0.35 x 0.5 = 1.365.
  EXPECT_NEAR(ServoTorqueRange(kLimits, Servo(0.35), 3.2).upper_n_m, 1.365, 1e-12);
}

// Driven at twice the no-load speed the motor can only brake, with 5.46 x (1 - 2) = -5.46 N·m
// whatever the controller asks.
TEST(Servo, PastTheNoLoadSpeedOnlyBrakingIsLeft) {
  const TorqueRange t = ServoTorqueRange(kLimits, Servo(), 12.8);
  EXPECT_NEAR(t.lower_n_m, -5.46, 1e-12);
  EXPECT_NEAR(t.upper_n_m, -5.46, 1e-12);
  const TorqueRange r = ServoTorqueRange(kLimits, Servo(), -12.8);
  EXPECT_NEAR(r.lower_n_m, 5.46, 1e-12);
  EXPECT_NEAR(r.upper_n_m, 5.46, 1e-12);
}

TEST(Servo, OldFlatModelIgnoresSpeedAndScalesWithEffort) {
  ServoOptions s = Servo();
  s.model = ServoModel::kConstraintFlat;
  s.effort_scale = 0.5;
  const TorqueRange t = ServoTorqueRange(kLimits, s, 6.0);
  EXPECT_DOUBLE_EQ(t.lower_n_m, -1.5);
  EXPECT_DOUBLE_EQ(t.upper_n_m, 1.5);
}

// The symmetric bound for one-sided motor rows: the forward end when speeding up, the braking
// end when slowing down.
TEST(Servo, BoundFollowsTheCommandedDirection) {
  EXPECT_NEAR(ServoTorqueBound(kLimits, Servo(), 3.2, 6.4), 2.73, 1e-12);
  EXPECT_NEAR(ServoTorqueBound(kLimits, Servo(), 3.2, 0.0), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(ServoTorqueBound(kLimits, Servo(), 12.8, 13.0), 0.0);
}

// The explicit torque: inertia x speed gap over the step, or over the response time when that is
// longer, clipped to the range.
TEST(Servo, ExplicitTorqueClosesTheGapWithinTheStepOrTheResponse) {
  ServoOptions s = Servo();
  const TorqueRange wide{-10.0, 10.0};
  EXPECT_DOUBLE_EQ(ExplicitServoTorque(0.01, 1.0, 1.2, wide, s, 0.002), 1.0);  // 0.01 * 0.2 / 0.002
  s.velocity_response_s = 0.008;
  EXPECT_DOUBLE_EQ(ExplicitServoTorque(0.01, 1.0, 1.2, wide, s, 0.002), 0.25);
  EXPECT_DOUBLE_EQ(ExplicitServoTorque(0.01, 1.0, 1.2, wide, s, 0.01),
                   0.2);  // a step longer than it
  EXPECT_DOUBLE_EQ(ExplicitServoTorque(0.01, 1.0, 1.2, {-0.1, 0.1}, s, 0.002), 0.1);
  EXPECT_DOUBLE_EQ(ExplicitServoTorque(0.01, 1.2, 1.0, {-0.1, 0.1}, s, 0.002), -0.1);
}

}  // namespace
}  // namespace evogait::sim
