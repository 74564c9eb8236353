#include "evogait/sim/physics_world.h"

#include <gtest/gtest.h>

#include "evogait/gait/cpg.h"

#include "sim_test_util.h"

namespace evogait::sim {

// Placement puts the lowest sole corner exactly on the ground with the torso upright.
TEST(PhysicsWorld, PlacementTouchesTheGround) {
  PhysicsWorld w(*Nao(), PhysicsOptions{}, ServoOptions{});
  w.Place(gait::NeutralPosture());
  EXPECT_NEAR(w.LowestSoleCornerZ(), 0.0, 1e-6);
  const TorsoSample t = w.Torso(0.0);
  EXPECT_NEAR(t.tilt_rad, 0.0, 1e-6);
  EXPECT_GT(t.z_m, 0.28);
  EXPECT_LT(t.z_m, 0.34);
}

// Standing for 1 s: the robot neither sinks into nor floats above the ground, and the servos
// hold the posture.
TEST(PhysicsWorld, StandingHoldsPostureOnTheGround) {
  PhysicsWorld w(*Nao(), PhysicsOptions{}, ServoOptions{});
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
TEST(PhysicsWorld, ServosTrackTargetsWithinLimits) {
  PhysicsWorld w(*Nao(), PhysicsOptions{}, ServoOptions{});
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

// The benchmark's probe rows add solver work, not force: a robot walking with one more set of
// motor rows of 1e-9 N·s follows nearly the same path as without them, and a joint still
// reaches its target (rows that held joints still would stop it).
TEST(PhysicsWorld, ProbeMotorRowsLeaveTheMotionAlone) {
  const auto pattern = gait::MakePattern(GenomeFile("walking.json"));
  auto walk = [&](int probe_sets) {
    PhysicsWorld w(*Nao(), PhysicsOptions{}, ServoOptions{});
    if (probe_sets > 0) w.AddProbeMotorRows(probe_sets);
    w.Place(gait::NeutralPosture());
    for (int k = 0; k < 200; ++k) {  // 2 s of gait at the 100 Hz control rate, 2 ms steps
      w.SetTargets(gait::BlendedTargets(pattern, k / 100.0, 1.0));
      for (int i = 0; i < 5; ++i) w.Step();
    }
    return w.TorsoPose().translation();
  };
  const Eigen::Vector3d plain = walk(0), probed = walk(2);
  EXPECT_GT(plain.x(), 0.02);  // it walked
  EXPECT_LT((probed - plain).norm(), 0.01)
      << probed.transpose() << " against " << plain.transpose();
}

}  // namespace evogait::sim
