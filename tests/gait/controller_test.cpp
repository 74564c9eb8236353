#include "evogait/gait/controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "walker.h"

namespace evogait::gait {
namespace {

using test_genomes::Walker;

GyroReading Gyro(double x, double y, double z) { return GyroReading{{x, y, z}}; }

}  // namespace

// The open-loop CPG reads nothing: any reading gives cpg.h's blended targets, bit for bit.
TEST(GaitController, OpenLoopIsTheBlendedCpg) {
  GaitController c(Walker(), 1.0);
  EXPECT_FALSE(c.closed_loop());
  const GaitPattern p = MakePattern(Walker());
  for (double t : {0.0, 0.3, 1.7}) {
    const LegTargets got = c.Targets(t, 0.01, Gyro(3.0, -2.0, 1.0));
    const LegTargets want = BlendedTargets(p, t, 1.0);
    for (std::size_t j = 0; j < kLegJointCount; ++j) EXPECT_EQ(got[j], want[j]) << LegJointName(static_cast<LegJoint>(j));
  }
  EXPECT_EQ(c.heading_rad(), 0.0);
}

// Each gyro gain moves its joints by gain x rate once blended in, and no other joint.
TEST(GaitController, GyroGainsCorrectTheirJoints) {
  Genome g = Walker();
  g.ankle_pitch_gyro_gain_s = 0.1;
  g.ankle_roll_gyro_gain_s = -0.2;
  g.hip_roll_gyro_gain_s = 0.05;
  GaitController c(g, 1.0);
  ASSERT_TRUE(c.closed_loop());
  const double t = 2.0;  // past the blend
  const LegTargets base = GaitTargets(MakePattern(Walker()), t);
  const LegTargets q = c.Targets(t, 0.0, Gyro(0.5, -1.5, 0.0));
  EXPECT_NEAR(q[Index(LegJoint::kLAnklePitch)] - base[Index(LegJoint::kLAnklePitch)], 0.1 * -1.5, 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kRAnklePitch)] - base[Index(LegJoint::kRAnklePitch)], 0.1 * -1.5, 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kLAnkleRoll)] - base[Index(LegJoint::kLAnkleRoll)], -0.2 * 0.5, 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kRAnkleRoll)] - base[Index(LegJoint::kRAnkleRoll)], -0.2 * 0.5, 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kLHipRoll)] - base[Index(LegJoint::kLHipRoll)], 0.05 * 0.5, 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kRHipRoll)] - base[Index(LegJoint::kRHipRoll)], 0.05 * 0.5, 1e-12);
  for (LegJoint j : {LegJoint::kLHipPitch, LegJoint::kRHipPitch, LegJoint::kLKneePitch, LegJoint::kRKneePitch})
    EXPECT_EQ(q[Index(j)], base[Index(j)]) << LegJointName(j);
}

// At gait start the corrections are blended out, as the gait is.
TEST(GaitController, CorrectionsBlendInWithTheGait) {
  Genome g = Walker();
  g.ankle_pitch_gyro_gain_s = 0.3;
  GaitController c(g, 1.0);
  const LegTargets q = c.Targets(0.0, 0.0, Gyro(0.0, 2.0, 0.0));
  EXPECT_EQ(q, NeutralPosture());
}

// The heading integrates the yaw rate; the left leg strides longer by k psi, the right shorter,
// capped at half the amplitude.
TEST(GaitController, HeadingScalesTheStrides) {
  Genome g = Walker();
  g.heading_gain_per_rad = 2.0;
  GaitController c(g, 0.0);
  for (int k = 0; k < 10; ++k) c.Targets(0.01 * k, 0.01, Gyro(0.0, 0.0, 0.5));
  EXPECT_NEAR(c.heading_rad(), 10 * 0.01 * 0.5, 1e-12);
  const double t = 0.2;  // sin(phi) = 1 at a quarter period of 1.25 Hz
  const LegTargets q = c.Targets(t, 0.0, Gyro(0.0, 0.0, 0.0));
  const double turn = 2.0 * 0.05;
  const LegTargets want = GaitTargets(MakePattern(Walker()), t, {1.0 + turn, 1.0 - turn});
  EXPECT_EQ(q[Index(LegJoint::kLHipPitch)], want[Index(LegJoint::kLHipPitch)]);
  EXPECT_EQ(q[Index(LegJoint::kRHipPitch)], want[Index(LegJoint::kRHipPitch)]);
  const double amp = 20.0 * std::acos(-1.0) / 180.0;
  EXPECT_NEAR(q[Index(LegJoint::kRHipPitch)] - (-25.0 * std::acos(-1.0) / 180.0), (1.0 - turn) * amp, 1e-9);
  // A large heading error is capped at +-50 %.
  for (int k = 0; k < 100; ++k) c.Targets(0.2, 0.01, Gyro(0.0, 0.0, 5.0));
  const LegTargets capped = c.Targets(t, 0.0, Gyro(0.0, 0.0, 0.0));
  EXPECT_NEAR(capped[Index(LegJoint::kRHipPitch)] - (-25.0 * std::acos(-1.0) / 180.0), 0.5 * amp, 1e-9);
}

}  // namespace evogait::gait
