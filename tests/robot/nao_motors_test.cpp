#include "evogait/robot/nao_motors.h"

#include <gtest/gtest.h>

#include "evogait/robot/robot_model.h"

namespace evogait::robot {
namespace {

// Joint-side figures printed in the early Nao documentation (TU Delft mirror, "Description of
// the motors"): 201.3 -> 238.45 deg/s and 11.97 N·m stall; 130.85 -> 366.83 deg/s and 7.78 N·m.
TEST(NaoMotors, JointSideFiguresMatchThePublishedOnes) {
  const auto roll = NaoJointDrive("LHipRoll");
  ASSERT_TRUE(roll.has_value());
  EXPECT_NEAR(roll->NoLoadSpeedRadPerS() * 180.0 / 3.14159265358979, 238.45, 0.1);
  EXPECT_NEAR(roll->StallTorqueNm(), 11.97, 0.02);
  const auto knee = NaoJointDrive("RKneePitch");
  ASSERT_TRUE(knee.has_value());
  EXPECT_NEAR(knee->NoLoadSpeedRadPerS() * 180.0 / 3.14159265358979, 366.83, 0.1);
  EXPECT_NEAR(knee->StallTorqueNm(), 7.78, 0.02);
}

// The rotor's inertia seen at the joint, N² J (docs/notes/actuator-sources.md §6a: 0.0162 kg·m²
// at 201.3, 0.0068 at 130.85), from the rotor's 4.0e-7 kg·m².
TEST(NaoMotors, ReflectedRotorInertiaIsNSquaredJ) {
  EXPECT_NEAR(NaoJointDrive("LHipRoll")->ReflectedInertiaKgM2(), 0.0162, 0.0001);
  EXPECT_NEAR(NaoJointDrive("RKneePitch")->ReflectedInertiaKgM2(), 0.0068, 0.0001);
  EXPECT_NEAR(NaoJointDrive("HeadYaw")->ReflectedInertiaKgM2(), 0.87e-7 * 150.27 * 150.27, 1e-9);
}

TEST(NaoMotors, EveryMovingJointOfTheUrdfHasADriveWhoseSpeedBoundsItsLimit) {
  const RobotModel m = RobotModel::LoadFile(DefaultUrdfPath());
  int revolute = 0;
  for (const auto& j : m.joints()) {
    if (j.type != JointType::kRevolute) continue;
    ++revolute;
    const auto d = NaoJointDrive(j.name);
    ASSERT_TRUE(d.has_value()) << j.name;
    // The URDF's velocity limit is the no-load speed (within the 150.72/150.27 transposition
    // of the URDF's HeadYaw, ShoulderPitch and ElbowYaw, 0.3 %); the hands use a slower figure.
    EXPECT_LE(j.velocity_limit_rad_per_s, d->NoLoadSpeedRadPerS() * 1.0001) << j.name;
    if (j.name.find("Hand") == std::string::npos) {
      EXPECT_NEAR(j.velocity_limit_rad_per_s, d->NoLoadSpeedRadPerS(), 0.004 * d->NoLoadSpeedRadPerS()) << j.name;
    }
  }
  EXPECT_EQ(revolute, 24);  // the model has no hand joints
  EXPECT_FALSE(NaoJointDrive("NoSuchJoint").has_value());
}

}  // namespace
}  // namespace evogait::robot
