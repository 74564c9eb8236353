#include "evogait/sim/sim_model.h"

#include <gtest/gtest.h>

#include "sim_test_util.h"

namespace evogait::sim {

// The simulated Nao has the ten actuated leg joints, and merging kept every gram.
TEST(SimModel, TenActuatedLegJointsAndFullMass) {
  const auto m = Nao();
  EXPECT_EQ(m->tree().bodies.size(), 11u);
  EXPECT_NEAR(m->tree().TotalMassKg(), m->robot().TotalMassKg(), 1e-12);
  int actuated = 0;
  for (int b : m->body_of_leg_joint()) actuated += b > 0 ? 1 : 0;
  EXPECT_EQ(actuated, 10);
  EXPECT_EQ(m->body_of_leg_joint()[gait::Index(gait::LegJoint::kLHipYawPitch)], -1);
}

// Each actuated joint carries its URDF limits; the base holds head, arms and pelvises.
TEST(SimModel, LimitsAndMergedBase) {
  const auto m = Nao();
  const int knee = m->body_of_leg_joint()[gait::Index(gait::LegJoint::kRKneePitch)];
  EXPECT_DOUBLE_EQ(m->limits()[static_cast<std::size_t>(knee)].effort_n_m, 3.0226);
  const auto& base = m->tree().bodies[0].merged_links;
  for (const char* link : {"torso", "Head", "l_wrist", "RPelvis"})
    EXPECT_NE(std::find(base.begin(), base.end(), link), base.end()) << link;
}

// The soles are the 162 x 86 mm foot boxes, their corners 45.11 mm below the ankle.
TEST(SimModel, SoleCorners) {
  const auto m = Nao();
  const auto corners = m->left_sole().Corners();
  for (const auto& c : corners) EXPECT_NEAR(c.z(), -0.04511, 1e-9);
  EXPECT_NEAR(corners[0].x() - corners[2].x(), 0.162, 1e-9);
  EXPECT_NEAR(corners[0].y() - corners[1].y(), 0.086, 1e-9);
}

// The whole-body scope actuates every revolute joint of the URDF (head, arms, hip yaw-pitch,
// legs) under its URDF name, and keeps every gram.
TEST(SimModel, WholeBodyActuatesEveryRevoluteJoint) {
  const auto m = SimModel::LoadFile(SimModel::DefaultUrdfPath(), Scope::kWholeBody);
  std::vector<std::string> revolute;
  for (const auto& j : m->robot().joints())
    if (j.type == robot::JointType::kRevolute) revolute.push_back(j.name);
  EXPECT_EQ(revolute.size(), 24u);
  EXPECT_EQ(m->tree().bodies.size(), revolute.size() + 1);
  for (const auto& name : revolute) EXPECT_GT(m->BodyOfJoint(name), 0) << name;
  EXPECT_EQ(m->BodyOfJoint("NoSuchJoint"), -1);
  EXPECT_NEAR(m->total_mass_kg(), Nao()->total_mass_kg(), 1e-9);
  EXPECT_GT(m->body_of_leg_joint()[gait::Index(gait::LegJoint::kLHipYawPitch)], 0);
  // The posture: legs as given, arms as held, everything inside its limits.
  const auto q = m->Posture(gait::NeutralPosture());
  EXPECT_DOUBLE_EQ(q[static_cast<std::size_t>(m->BodyOfJoint("RElbowYaw"))], HeldArmPosture().at("RElbowYaw"));
  EXPECT_DOUBLE_EQ(q[static_cast<std::size_t>(m->BodyOfJoint("LKneePitch"))],
                   gait::NeutralPosture()[gait::Index(gait::LegJoint::kLKneePitch)]);
}

}  // namespace evogait::sim
