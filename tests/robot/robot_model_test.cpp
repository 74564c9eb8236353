#include "evogait/robot/robot_model.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"
#include "test_model.h"

namespace evogait::robot {

// The Nao H25 V5 weighs 5.305 kg (sum of the real links) within 1 %.
TEST(RobotModel, NaoTotalMass) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  EXPECT_NEAR(m.TotalMassKg(), 5.30535, 0.01 * 5.305);
  EXPECT_EQ(m.name(), "nao_h25_v5");
}

// Joint limits, velocity and effort limits are read as the facts give them.
TEST(RobotModel, NaoJointLimits) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  const Joint& knee = m.JointNamed("LKneePitch");
  EXPECT_EQ(knee.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(knee.lower_rad, -0.0923279);
  EXPECT_DOUBLE_EQ(knee.upper_rad, 2.11255);
  EXPECT_DOUBLE_EQ(knee.velocity_limit_rad_per_s, 6.40239);
  EXPECT_DOUBLE_EQ(knee.effort_limit_n_m, 3.023);
  const Joint& rroll = m.JointNamed("RHipRoll");
  EXPECT_DOUBLE_EQ(rroll.lower_rad, -0.79046);
  EXPECT_DOUBLE_EQ(rroll.upper_rad, 0.379435);
  EXPECT_EQ(m.RevoluteJointCount(), 24);
}

// The leg chain runs torso -> pelvis -> hip -> thigh -> tibia -> ankle -> foot -> sole, and the
// two hip yaw-pitch joints are one motor (RHipYawPitch mimics LHipYawPitch) on 45-degree axes.
TEST(RobotModel, NaoLegChainAndHipYawPitch) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  std::vector<std::string> chain;
  int link = *m.FindLink("l_sole");
  while (link != m.root_link()) {
    chain.push_back(m.links()[static_cast<std::size_t>(link)].name);
    link = m.joints()[static_cast<std::size_t>(m.links()[static_cast<std::size_t>(link)].parent_joint)].parent_link;
  }
  chain.push_back(m.links()[static_cast<std::size_t>(link)].name);
  const std::vector<std::string> expected = {"l_sole", "l_ankle", "LAnklePitch", "LTibia", "LThigh",
                                             "LHip",   "LPelvis", "torso"};
  EXPECT_EQ(chain, expected);
  const Joint& r = m.JointNamed("RHipYawPitch");
  EXPECT_EQ(r.mimic_of, "LHipYawPitch");
  EXPECT_DOUBLE_EQ(r.mimic_multiplier, 1.0);
  EXPECT_NEAR(m.JointNamed("LHipYawPitch").axis.z(), -std::sqrt(0.5), 1e-5);
}

// Feet have a 162 x 86 mm sole box whose bottom is 45.11 mm below the ankle axis.
TEST(RobotModel, NaoSoleGeometry) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  const Link& foot = m.LinkNamed("l_ankle");
  ASSERT_FALSE(foot.collisions.empty());
  const CollisionShape& sole = foot.collisions[0];
  EXPECT_EQ(sole.type, ShapeType::kBox);
  EXPECT_NEAR(sole.box_size_m.x(), 0.162, 1e-9);
  EXPECT_NEAR(sole.box_size_m.y(), 0.086, 1e-9);
  EXPECT_NEAR(sole.pose.translation().z() - sole.box_size_m.z() / 2, -0.04511, 1e-9);
  EXPECT_NEAR(sole.pose.translation().x() + sole.box_size_m.x() / 2, 0.114, 1e-9);
}

// Combining mass properties follows the parallel-axis theorem: two point masses 1 m apart.
TEST(RobotModel, CombineUsesParallelAxisTheorem) {
  Inertial a{1.0, Eigen::Vector3d(0, 0, 0), Eigen::Matrix3d::Zero()};
  Inertial b{1.0, Eigen::Vector3d(1, 0, 0), Eigen::Matrix3d::Zero()};
  const Inertial c = Combine(a, b);
  EXPECT_DOUBLE_EQ(c.mass_kg, 2.0);
  EXPECT_DOUBLE_EQ(c.com_m.x(), 0.5);
  EXPECT_DOUBLE_EQ(c.inertia_about_com_kg_m2(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(c.inertia_about_com_kg_m2(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(c.inertia_about_com_kg_m2(2, 2), 0.5);
}

// Transforming mass properties rotates the tensor and moves the centre of mass.
TEST(RobotModel, TransformRotatesInertia) {
  Eigen::Matrix3d i = Eigen::Vector3d(1, 2, 3).asDiagonal();
  Inertial in{2.0, Eigen::Vector3d(1, 0, 0), i};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(0, 0, 1);
  const Inertial out = Transform(in, t);
  EXPECT_NEAR(out.com_m.y(), 1.0, 1e-12);
  EXPECT_NEAR(out.com_m.z(), 1.0, 1e-12);
  EXPECT_NEAR(out.inertia_about_com_kg_m2(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(out.inertia_about_com_kg_m2(1, 1), 1.0, 1e-12);
}

// Malformed URDF and unsupported joints are invalid-argument errors, not crashes.
TEST(RobotModel, RejectsBadUrdf) {
  EXPECT_THROW(RobotModel::FromUrdf("<robot"), Error);
  const std::string prismatic = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)";
  try {
    RobotModel::FromUrdf(prismatic);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("joint j"), std::string::npos);
  }
}

}  // namespace evogait::robot
