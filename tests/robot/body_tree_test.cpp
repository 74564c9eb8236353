#include "evogait/robot/body_tree.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"
#include "test_model.h"

namespace evogait::robot {
namespace {

// Whole-body CoM of the full URDF tree at the given held angles, in the root frame, computed
// link by link (independently of Reduce).
Eigen::Vector3d CenterOfMass(const RobotModel& m, const std::map<std::string, double>& q) {
  std::vector<Eigen::Isometry3d> pose(m.links().size(), Eigen::Isometry3d::Identity());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < m.links().size(); ++i) {
    const Link& l = m.links()[i];
    if (l.parent_joint >= 0) {
      const Joint& j = m.joints()[static_cast<std::size_t>(l.parent_joint)];
      const auto it = q.find(j.name);
      pose[i] = pose[static_cast<std::size_t>(j.parent_link)] * j.origin *
                JointMotion(j, it == q.end() ? 0.0 : it->second);
    }
    sum += l.inertial.mass_kg * (pose[i] * l.inertial.com_m);
    mass += l.inertial.mass_kg;
  }
  return sum / mass;
}

}  // namespace

// Welding every joint gives one body with the robot's mass and the documented zero-pose CoM
// (0.02118, 0, -0.03555) m in the torso frame.
TEST(BodyTree, FullyWeldedNaoMatchesDocumentedCom) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  const BodyTree t = Reduce(m, {}, {});
  ASSERT_EQ(t.bodies.size(), 1u);
  EXPECT_NEAR(t.TotalMassKg(), m.TotalMassKg(), 1e-12);
  EXPECT_NEAR(t.bodies[0].inertial.com_m.x(), 0.02118, 1e-4);
  EXPECT_NEAR(t.bodies[0].inertial.com_m.y(), 0.0, 1e-4);
  EXPECT_NEAR(t.bodies[0].inertial.com_m.z(), -0.03555, 1e-4);
}

// Merging held links at non-zero angles keeps the mass and the whole-body CoM exactly.
TEST(BodyTree, ReductionPreservesMassAndCom) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  const std::map<std::string, double> held = {{"LShoulderPitch", 1.4}, {"RElbowRoll", 0.6}};
  const std::vector<std::string> legs = {"LHipPitch", "LKneePitch", "RHipPitch", "RKneePitch"};
  const BodyTree t = Reduce(m, legs, held);
  EXPECT_EQ(t.bodies.size(), 5u);
  const auto poses = ForwardKinematics(t, Eigen::Isometry3d::Identity(), std::vector<double>(t.bodies.size(), 0.0));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.bodies.size(); ++i)
    sum += t.bodies[i].inertial.mass_kg * (poses[i] * t.bodies[i].inertial.com_m);
  const Eigen::Vector3d com = sum / t.TotalMassKg();
  EXPECT_NEAR((com - CenterOfMass(m, held)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.TotalMassKg(), m.TotalMassKg(), 1e-12);
}

// In the zero pose the sole is 333.01 mm below the torso frame and the legs are straight.
TEST(BodyTree, ZeroPoseSoleHeight) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  const BodyTree t = Reduce(m, {"LHipPitch", "LAnkleRoll"}, {});
  const int foot = t.BodyOfLink("l_sole");
  ASSERT_GT(foot, 0);
  const auto poses = ForwardKinematics(t, Eigen::Isometry3d::Identity(), std::vector<double>(t.bodies.size(), 0.0));
  const Eigen::Vector3d sole = poses[static_cast<std::size_t>(foot)] * LinkInBody(m, t, {}, "l_sole").translation();
  EXPECT_NEAR(sole.z(), -0.33301, 1e-9);
  EXPECT_NEAR(sole.y(), 0.05, 1e-9);
}

// A bent knee moves the foot along the arc the joint axis allows.
TEST(BodyTree, ForwardKinematicsBendsAboutTheAxis) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  const BodyTree t = Reduce(m, {"LKneePitch"}, {});
  ASSERT_EQ(t.bodies.size(), 2u);
  const auto poses = ForwardKinematics(t, Eigen::Isometry3d::Identity(), {0.0, M_PI / 2});
  // Knee axis is +y: a positive bend swings the tibia backwards (-x).
  const Eigen::Vector3d ankle = poses[1] * Eigen::Vector3d(0, 0, -0.1029);
  EXPECT_NEAR(ankle.x(), -0.1029, 1e-9);
  EXPECT_NEAR(ankle.z(), -0.185, 1e-9);
}

// Asking to actuate a joint that does not exist is an error naming it.
TEST(BodyTree, UnknownJointIsAnError) {
  const RobotModel m = RobotModel::FromUrdf(NaoUrdfText());
  try {
    Reduce(m, {"LToePitch"}, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("LToePitch"), std::string::npos);
  }
}

}  // namespace evogait::robot
