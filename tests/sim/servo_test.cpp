#include "evogait/sim/servo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "evogait/gait/cpg.h"

namespace evogait::sim {
namespace {

// A knee-like joint: limits +-1 rad, 6.4 rad/s velocity limit, 3.0 N·m continuous, a motor with
// 7.8 N·m stall torque (ideal gearbox) and a 6.4 rad/s no-load speed.
constexpr ActuatorLimits kLimits{-1.0, 1.0, 6.4, 3.0, 7.8, 6.4, 0.0068};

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

// ---- the "nao-dc" model ----

ServoOptions Dc() {
  ServoOptions s;
  s.model = ServoModel::kNaoDc;
  s.backlash_deg = 0.0;
  s.coulomb_friction_n_m = 0.0;
  s.viscous_friction_n_m_s = 0.0;
  s.encoder_bits = 0;
  return s;
}

// At rest and at full duty the joint gets the motor's stall torque through the gearbox; at the
// no-load speed the motor gives nothing; in between its line (7.8 N·m, 6.4 rad/s, efficiency 0.7).
TEST(DcJointServo, FollowsTheMotorsLine) {
  DcJointServo j(kLimits, Dc(), 0.0);
  EXPECT_DOUBLE_EQ(j.Torque(0.5, 0.0, 0.0, 0.002), 0.7 * 7.8);
  EXPECT_NEAR(j.Torque(0.5, 0.0, 6.4, 0.002), 0.0, 1e-12);
  EXPECT_NEAR(j.Torque(0.5, 0.0, 3.2, 0.002), 0.7 * 3.9, 1e-12);
  EXPECT_NEAR(j.Torque(-0.5, 0.0, 0.0, 0.002), -0.7 * 7.8, 1e-12);
  // The board's duty: 8 per radian of error, so half the stall torque at 1/16 rad.
  EXPECT_NEAR(j.Torque(1.0 / 16.0, 0.0, 0.0, 0.002), 0.5 * 0.7 * 7.8, 1e-12);
  // Braking against the motion is capped at the stiffness times the stall torque.
  EXPECT_NEAR(j.Torque(-0.5, 0.0, 3.2, 0.002), -0.7 * 7.8, 1e-12);
  ServoOptions soft = Dc();
  soft.stiffness = 0.5;
  soft.supply_ratio = 0.9;
  DcJointServo k(kLimits, soft, 0.0);
  EXPECT_NEAR(k.Torque(0.5, 0.0, 0.0, 0.002), 0.7 * 0.5 * 7.8, 1e-12);
  EXPECT_NEAR(k.Torque(0.5, 0.0, 0.9 * 6.4, 0.002), 0.0, 1e-12);  // the supply scales the free speed
}

// Coulomb and viscous friction of the gears oppose the joint's motion.
TEST(DcJointServo, FrictionOpposesTheMotion) {
  ServoOptions s = Dc();
  s.coulomb_friction_n_m = 0.1;
  s.viscous_friction_n_m_s = 0.02;
  DcJointServo j(kLimits, s, 0.0);
  const double target = 0.0;  // no error: the motor only brakes (back-EMF)
  const double back_emf = 0.7 * 7.8 / 6.4;
  EXPECT_NEAR(j.Torque(target, 0.0, 1.0, 0.002), -back_emf * 1.0 - 0.1 * std::tanh(100.0) - 0.02, 1e-12);
  EXPECT_NEAR(j.Torque(target, 0.0, -1.0, 0.002), back_emf + 0.1 * std::tanh(100.0) + 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(j.Torque(target, 0.0, 0.0, 0.002), 0.0);
}

// The gears' play: the motor side crosses it at its free speed transmitting nothing, then
// drives the joint; a reversal crosses it again.
TEST(DcJointServo, BacklashTransmitsNothingWhileTheMotorCrossesThePlay) {
  ServoOptions s = Dc();
  s.backlash_deg = 2.0;  // 1° each side of the middle, where the motor side starts
  DcJointServo j(kLimits, s, 0.0);
  const double h = 0.001, half = std::numbers::pi / 180.0;
  int idle = 0;
  while (j.Torque(0.5, 0.0, 0.0, h) == 0.0 && idle < 1000) ++idle;
  // Full duty: the free speed 6.4 rad/s crosses 1° (0.01745 rad) in 2.7 ms, 3 steps of 1 ms.
  EXPECT_EQ(idle, static_cast<int>(std::ceil(half / (6.4 * h))));
  EXPECT_DOUBLE_EQ(j.gap_rad(), half);
  EXPECT_DOUBLE_EQ(j.Torque(0.5, 0.0, 0.0, h), 0.7 * 7.8);
  // Reversed: nothing while the motor side crosses the whole play (2°, 6 steps).
  int reversed = 0;
  while (j.Torque(-0.5, 0.0, 0.0, h) == 0.0 && reversed < 1000) ++reversed;
  EXPECT_EQ(reversed, static_cast<int>(std::ceil(2.0 * half / (6.4 * h))));
  EXPECT_DOUBLE_EQ(j.gap_rad(), -half);
}

// The board reads a 12-bit encoder with the joint's calibration offset: the loop holds the
// measured angle at the target, so the joint settles off by the offset.
TEST(DcJointServo, TheBoardSeesAQuantisedOffsetAngle) {
  ServoOptions s = Dc();
  s.encoder_bits = 12;
  const double step = 2.0 * std::numbers::pi / 4096.0;
  DcJointServo exact(kLimits, s, 0.0);
  EXPECT_DOUBLE_EQ(exact.MeasuredAngle(0.4 * step), 0.0);
  EXPECT_DOUBLE_EQ(exact.MeasuredAngle(0.6 * step), step);
  EXPECT_DOUBLE_EQ(exact.MeasuredAngle(-3.4 * step), -3.0 * step);
  const double offset = std::numbers::pi / 180.0;  // 1°
  DcJointServo off(kLimits, s, offset);
  EXPECT_NEAR(off.MeasuredAngle(0.0), offset, step / 2.0);
  // No torque where the measured angle meets the target: at the true angle target - offset.
  const double at = 0.2 - off.MeasuredAngle(0.0);
  EXPECT_NEAR(off.Torque(0.2, at, 0.0, 0.002), 0.0, 0.7 * 7.8 * 8.0 * step);
}

// Each motor's rotor inertia through its gearbox is the joint's armature under nao-dc; the
// other models keep the one armature of the options.
TEST(DcJointServo, TheArmatureIsEachMotorsReflectedInertia) {
  ServoOptions s = Dc();
  EXPECT_DOUBLE_EQ(JointArmature(kLimits, s), 0.0068);
  s.rotor_inertia_scale = 1.5;
  EXPECT_DOUBLE_EQ(JointArmature(kLimits, s), 1.5 * 0.0068);
  EXPECT_DOUBLE_EQ(JointArmature(kLimits, ServoOptions{}), 0.02);
  s.calibration_offsets_deg.assign(gait::kLegJointCount, 0.0);
  s.calibration_offsets_deg[3] = 0.5;
  const auto offsets = CalibrationOffsetsRad(s);
  ASSERT_EQ(offsets.size(), gait::kLegJointCount);
  EXPECT_DOUBLE_EQ(offsets[3], 0.5 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(offsets[0], 0.0);
}

}  // namespace
}  // namespace evogait::sim
