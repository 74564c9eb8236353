#include "evogait/gait/cpg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "walker.h"

namespace evogait::gait {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using test_genomes::Walker;

}  // namespace

// Left leg = right leg half a period later: pitch joints equal, roll joints mirrored.
TEST(Cpg, LeftLegIsRightLegHalfAPeriodLater) {
  const GaitPattern p = MakePattern(Walker());
  const double half_period = 0.5 / 1.25;
  for (double t : {0.0, 0.13, 0.77, 2.4}) {
    const LegTargets now = GaitTargets(p, t);
    const LegTargets later = GaitTargets(p, t + half_period);
    EXPECT_NEAR(later[Index(LegJoint::kLHipPitch)], now[Index(LegJoint::kRHipPitch)], 1e-12);
    EXPECT_NEAR(later[Index(LegJoint::kLKneePitch)], now[Index(LegJoint::kRKneePitch)], 1e-12);
    EXPECT_NEAR(later[Index(LegJoint::kLAnklePitch)], now[Index(LegJoint::kRAnklePitch)], 1e-12);
    EXPECT_NEAR(later[Index(LegJoint::kLHipRoll)], -now[Index(LegJoint::kRHipRoll)], 1e-12);
    EXPECT_NEAR(later[Index(LegJoint::kLAnkleRoll)], -now[Index(LegJoint::kRAnkleRoll)], 1e-12);
  }
}

// Hip yaw is held at 0; the ankle roll cancels the hip roll; the sway is parallel.
TEST(Cpg, YawHeldAndRollCoupled) {
  const GaitPattern p = MakePattern(Walker());
  for (double t = 0.0; t < 2.0; t += 0.05) {
    const LegTargets q = GaitTargets(p, t);
    EXPECT_EQ(q[Index(LegJoint::kLHipYawPitch)], 0.0);
    EXPECT_EQ(q[Index(LegJoint::kRHipYawPitch)], 0.0);
    EXPECT_DOUBLE_EQ(q[Index(LegJoint::kRAnkleRoll)], -q[Index(LegJoint::kRHipRoll)]);
    EXPECT_NEAR(q[Index(LegJoint::kLHipRoll)], q[Index(LegJoint::kRHipRoll)], 1e-12);
  }
}

// The equations in the header, evaluated by hand at one instant.
TEST(Cpg, MatchesHeaderEquations) {
  const Genome g = Walker();
  const double t = 0.3;
  const double phi = 2.0 * std::numbers::pi * g.frequency_hz * t;
  const LegTargets q = GaitTargets(MakePattern(g), t);
  EXPECT_NEAR(q[Index(LegJoint::kRHipPitch)], (-25 + 20 * std::sin(phi)) * kDeg, 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kRKneePitch)], 40 * kDeg + 15 * kDeg * std::sin(phi - 1.2), 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kRAnklePitch)], -20 * kDeg + 10 * kDeg * std::sin(phi + 0.7), 1e-12);
  EXPECT_NEAR(q[Index(LegJoint::kRHipRoll)], 0.5 * kMaxSwingRollDeg * kDeg * std::cos(phi), 1e-12);
}

// Swing amplitude is a percentage of the 20 degree maximum roll.
TEST(Cpg, SwingAmplitudeIsAPercentage) {
  Genome g = Walker();
  g.swing_amplitude = 100;
  double max_roll = 0.0;
  for (double t = 0.0; t < 1.0; t += 0.001)
    max_roll = std::max(max_roll, std::fabs(GaitTargets(MakePattern(g), t)[Index(LegJoint::kRHipRoll)]));
  EXPECT_NEAR(max_roll, 20.0 * kDeg, 1e-4);
}

// The blend starts exactly at the neutral posture and ends exactly on the gait.
TEST(Cpg, BlendGoesFromNeutralToGait) {
  const GaitPattern p = MakePattern(Walker());
  EXPECT_EQ(BlendedTargets(p, 0.0, 1.0), NeutralPosture());
  EXPECT_EQ(BlendedTargets(p, 1.0, 1.0), GaitTargets(p, 1.0));
  EXPECT_EQ(BlendedTargets(p, 0.3, 0.0), GaitTargets(p, 0.3));
  const LegTargets mid = BlendedTargets(p, 0.5, 1.0);
  const double n = NeutralPosture()[Index(LegJoint::kRHipPitch)];
  const double gt = GaitTargets(p, 0.5)[Index(LegJoint::kRHipPitch)];
  EXPECT_NEAR(mid[Index(LegJoint::kRHipPitch)], n + 0.5 * (gt - n), 1e-12);
}

// The neutral posture has flat feet: hip + knee + ankle pitch = 0 on each leg.
TEST(Cpg, NeutralPostureHasFlatFeet) {
  const LegTargets n = NeutralPosture();
  EXPECT_NEAR(n[Index(LegJoint::kLHipPitch)] + n[Index(LegJoint::kLKneePitch)] + n[Index(LegJoint::kLAnklePitch)], 0, 1e-12);
  EXPECT_NEAR(n[Index(LegJoint::kRHipPitch)] + n[Index(LegJoint::kRKneePitch)] + n[Index(LegJoint::kRAnklePitch)], 0, 1e-12);
  EXPECT_LT(n[Index(LegJoint::kRHipPitch)], 0.0);
}

}  // namespace evogait::gait
