#include "evogait/engines/bullet_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "evogait/gait/cpg.h"

#include "sim_test_util.h"

namespace evogait::sim {

// Placement puts the lowest sole corner exactly on the ground with the torso upright.
TEST(BulletWorld, PlacementTouchesTheGround) {
  bullet::BulletWorld w(*Nao(), PhysicsOptions{}, ServoOptions{});
  w.Place(gait::NeutralPosture());
  EXPECT_NEAR(w.LowestSoleCornerZ(), 0.0, 1e-6);
  const TorsoSample t = w.Torso(0.0);
  EXPECT_NEAR(t.tilt_rad, 0.0, 1e-6);
  EXPECT_GT(t.z_m, 0.28);
  EXPECT_LT(t.z_m, 0.34);
}

// Standing for 1 s: the robot neither sinks into nor floats above the ground, and the servos
// hold the posture.
TEST(BulletWorld, StandingHoldsPostureOnTheGround) {
  bullet::BulletWorld w(*Nao(), PhysicsOptions{}, ServoOptions{});
  const auto posture = gait::NeutralPosture();
  w.Place(posture);
  for (int i = 0; i < 500; ++i) w.Step();
  EXPECT_NEAR(w.time_s(), 1.0, 1e-9);
  EXPECT_NEAR(w.LowestSoleCornerZ(), 0.0, 2e-3);
  const auto q = w.JointAngles();
  for (std::size_t j = 0; j < q.size(); ++j) EXPECT_NEAR(q[j], posture[j], 0.02) << j;
}

// Joint targets move the joints: a knee target reached within a few tenths of a second, and
// targets beyond the limits are clipped.
TEST(BulletWorld, ServosTrackTargetsWithinLimits) {
  bullet::BulletWorld w(*Nao(), PhysicsOptions{}, ServoOptions{});
  auto posture = gait::NeutralPosture();
  w.Place(posture);
  posture[gait::Index(gait::LegJoint::kLHipRoll)] = 0.1;
  posture[gait::Index(gait::LegJoint::kRHipRoll)] = 0.1;
  posture[gait::Index(gait::LegJoint::kLAnkleRoll)] = -0.1;
  posture[gait::Index(gait::LegJoint::kRAnkleRoll)] = -3.0;  // beyond the -0.769 rad limit
  w.SetTargets(posture);
  for (int i = 0; i < 250; ++i) w.Step();
  const auto q = w.JointAngles();
  EXPECT_NEAR(q[gait::Index(gait::LegJoint::kLHipRoll)], 0.1, 0.02);
  EXPECT_GT(q[gait::Index(gait::LegJoint::kRAnkleRoll)], -0.80);
}

namespace {

constexpr double kHeadOffsetRad = 2e-5;

// The head yaw's speed after one step of the standing whole-body robot whose head target is
// kHeadOffsetRad off its posture (a light subtree on a heavy, supported torso).
double HeadYawSpeedAfterOneStep(const PhysicsOptions& physics, const ServoOptions& servo) {
  static const auto whole = SimModel::LoadFile(SimModel::DefaultUrdfPath(), Scope::kWholeBody);
  const int head = whole->BodyOfJoint("HeadYaw");
  EXPECT_GT(head, 0);
  bullet::BulletWorld w(*whole, physics, servo);
  std::vector<double> targets = whole->Posture(gait::NeutralPosture());
  w.Place(gait::NeutralPosture());
  targets[static_cast<std::size_t>(head)] += kHeadOffsetRad;
  w.SetBodyTargets(targets);
  w.Step();
  return w.BodyJointSpeeds()[static_cast<std::size_t>(head)];
}

}  // namespace

// The explicit servo gives each joint the torque that reaches the commanded speed within one
// step for the joint's own inertia, armature included. The head yaw of the standing whole-body
// robot (a light subtree on a heavy, supported torso) gets a small target offset, so the torque
// stays inside the motor's range: after one step its speed is the servo law's command,
// gain * offset, computed here. A wrong inertia (the armature left out of it, or missing from
// Bullet's dynamics, at 0.5 kg·m² 30 times the head's own) would miss it by that factor.
TEST(BulletWorld, ExplicitServoReachesTheCommandInOneStep) {
  // (Without armature the head's reaction turns the torso a little within the step, and the
  // joint overshoots by 13 %: the diagonal of the mass matrix ignores the coupling.)
  for (double armature : {0.02, 0.5}) {
    ServoOptions servo;
    servo.armature_kg_m2 = armature;
    ASSERT_EQ(servo.model, ServoModel::kIdeal);
    const double expected = servo.position_gain_per_s * kHeadOffsetRad;  // 1 mrad/s
    EXPECT_NEAR(HeadYawSpeedAfterOneStep(PhysicsOptions{}, servo), expected, 0.05 * expected)
        << armature;
  }
}

// With a response time of four steps, the explicit servo's torque closes a quarter of the gap to
// the commanded speed in one step (the same head yaw as above).
TEST(BulletWorld, ExplicitServoWithAResponseTimeClosesItsShareOfTheGap) {
  PhysicsOptions physics;
  physics.time_step_s = 0.0005;
  ServoOptions servo;
  servo.velocity_response_s = 4 * physics.time_step_s;
  const double expected = 0.25 * servo.position_gain_per_s * kHeadOffsetRad;
  EXPECT_NEAR(HeadYawSpeedAfterOneStep(physics, servo), expected, 0.05 * expected);
}

// The constraint servo has no response time: its rows reach the command within the step, and
// the field changes nothing at a step finer than it.
TEST(BulletWorld, ConstraintServoIgnoresTheResponseTime) {
  PhysicsOptions physics;
  physics.time_step_s = 0.0005;
  auto run = [&](double response_s) {
    ServoOptions rows;
    rows.model = ServoModel::kConstraint;
    rows.velocity_response_s = response_s;
    bullet::BulletWorld w(*Nao(), physics, rows);
    w.Place(gait::NeutralPosture());
    const auto pattern = gait::MakePattern(GenomeFile("walking.json"));
    for (int k = 0; k < 50; ++k) {
      w.SetTargets(gait::BlendedTargets(pattern, k / 100.0, 1.0));
      for (int i = 0; i < 20; ++i) w.Step();
    }
    return w.JointAngles();
  };
  EXPECT_EQ(run(0.0), run(0.008));
}

// The constraint servo (the motor rows of the physics before the explicit servo) still holds a
// standing posture, and it and the explicit servo both walk the committed gait forwards.
TEST(BulletWorld, ConstraintServoStandsAndWalks) {
  ServoOptions rows;
  rows.model = ServoModel::kConstraint;
  rows.armature_kg_m2 = 0.0;
  {
    bullet::BulletWorld w(*Nao(), PhysicsOptions{}, rows);
    const auto posture = gait::NeutralPosture();
    w.Place(posture);
    for (int i = 0; i < 500; ++i) w.Step();
    const auto q = w.JointAngles();
    for (std::size_t j = 0; j < q.size(); ++j) EXPECT_NEAR(q[j], posture[j], 0.02) << j;
  }
  const auto pattern = gait::MakePattern(GenomeFile("transfer.json"));
  for (const ServoOptions& servo : {rows, ServoOptions{}}) {
    bullet::BulletWorld w(*Nao(), PhysicsOptions{}, servo);
    w.Place(gait::NeutralPosture());
    for (int k = 0; k < 300; ++k) {  // 3 s of gait at the 100 Hz control rate
      w.SetTargets(gait::BlendedTargets(pattern, k / 100.0, 1.0));
      for (int i = 0; i < 5; ++i) w.Step();
    }
    EXPECT_GT(w.TorsoPose().translation().x(), 0.2) << fields::NameOf(kServoModels, servo.model);
    EXPECT_GT(w.TorsoPose().translation().z(), 0.25) << fields::NameOf(kServoModels, servo.model);
  }
}

}  // namespace evogait::sim
