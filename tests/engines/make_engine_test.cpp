// The honest-physics rules, in both engines (MakeEngine): the motors' torque-speed limit, the
// joints' hard stops and the legs' collision with each other.
#include "evogait/engines/make_engine.h"
#include "evogait/sim/engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "evogait/robot/body_tree.h"
#include "evogait/sim/servo.h"
#include "sim_test_util.h"

namespace evogait::sim {
namespace {

using gait::Index;
using gait::LegJoint;

class EngineTest : public ::testing::TestWithParam<EngineKind> {
 protected:
  std::unique_ptr<Engine> Make(const PhysicsOptions& p, const ServoOptions& s = {}) {
    return engines::MakeEngine(GetParam(), *Nao(), p, s);
  }
};

std::string Name(const ::testing::TestParamInfo<EngineKind>& info) { return std::string(ToString(info.param)); }

// A knee swung as fast as the servo commands in zero gravity: while the motor drives the joint
// forwards its torque stays under the torque-speed line at the speed it had, and the joint
// gets near its no-load speed (so the line is what bounds it).
TEST_P(EngineTest, MotorTorqueFallsWithSpeed) {
  PhysicsOptions p;
  p.gravity_mps2 = 0.0;
  const ServoOptions servo;
  auto w = Make(p, servo);
  auto q = gait::NeutralPosture();
  q[Index(LegJoint::kLKneePitch)] = 0.0;
  w->Place(q);
  q[Index(LegJoint::kLKneePitch)] = 2.1;
  w->SetTargets(q);
  const int knee_body = Nao()->body_of_leg_joint()[Index(LegJoint::kLKneePitch)];
  const ActuatorLimits& lim = Nao()->limits()[static_cast<std::size_t>(knee_body)];
  double fastest = 0.0;
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const double before = w->JointSpeeds()[Index(LegJoint::kLKneePitch)];
    w->Step();
    const double tau = w->MotorTorques()[Index(LegJoint::kLKneePitch)];
    fastest = std::max(fastest, before);
    if (tau * before > 0.0 && before > 0.3 * lim.no_load_speed_rad_per_s) {
      ++checked;
      EXPECT_LE(tau, ServoTorqueRange(lim, servo, before).upper_n_m + 0.02) << "step " << i << " at " << before;
    }
  }
  EXPECT_GT(checked, 5);
  EXPECT_GT(fastest, 0.55 * lim.no_load_speed_rad_per_s);
}

// With servos too weak to carry the robot (1 % of their torque), the crouched robot folds up
// under its own weight: every joint stays within its URDF limits (plus a small tolerance), and
// some joint is pressed against its stop. Without hard stops the same fold passes a limit.
TEST_P(EngineTest, HardStopsHoldJointsWithinTheirLimits) {
  auto fold = [&](bool hard_stops) {
    PhysicsOptions p;
    p.model = hard_stops ? PhysicsModel::kCurrent : PhysicsModel::kFreeJoints;
    ServoOptions s;
    s.effort_scale = 0.01;
    auto w = Make(p, s);
    w->Place(gait::NeutralPosture());
    double worst_excess = -1.0;  // largest (angle - limit) over joints and steps
    for (int i = 0; i < 1000; ++i) {
      w->Step();
      const auto angles = w->JointAngles();
      for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
        const int b = Nao()->body_of_leg_joint()[j];
        if (b <= 0) continue;
        const auto& lim = Nao()->limits()[static_cast<std::size_t>(b)];
        worst_excess = std::max({worst_excess, angles[j] - lim.upper_rad, lim.lower_rad - angles[j]});
      }
    }
    return worst_excess;
  };
  const double with = fold(true);
  EXPECT_LT(with, 0.06);  // 3.4 degrees, with the whole robot folding onto its stops
  EXPECT_GT(with, -0.03);  // pressed against a stop
  EXPECT_GT(fold(false), 0.1);
}

// How deep two sole boxes interpenetrate (m; negative: the gap between them), by the separating
// axis test over the 15 axes of two oriented boxes. Each box is its bottom corners (Soles())
// raised by the sole's thickness.
struct Box {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;  // columns: unit axes
  Eigen::Vector3d half;
};
Box SoleBox(const Engine::SoleState& s, double thickness_m) {
  const auto& c = s.corners_m;  // (+x,+y), (+x,-y), (-x,+y), (-x,-y) in the sole's frame
  Box b;
  const Eigen::Vector3d ex = (c[0] - c[2]), ey = (c[0] - c[1]);
  b.axes.col(0) = ex.normalized();
  b.axes.col(1) = ey.normalized();
  b.axes.col(2) = ex.cross(ey).normalized();
  b.half = Eigen::Vector3d(ex.norm() / 2, ey.norm() / 2, thickness_m / 2);
  b.centre = (c[0] + c[1] + c[2] + c[3]) / 4.0 + b.axes.col(2) * thickness_m / 2;
  return b;
}
double Penetration(const Box& a, const Box& b) {
  double depth = 1e9;
  auto axis = [&](const Eigen::Vector3d& v) {
    if (v.norm() < 1e-9) return;
    const Eigen::Vector3d n = v.normalized();
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += a.half[i] * std::abs(a.axes.col(i).dot(n));
      rb += b.half[i] * std::abs(b.axes.col(i).dot(n));
    }
    depth = std::min(depth, ra + rb - std::abs((b.centre - a.centre).dot(n)));
  };
  for (int i = 0; i < 3; ++i) {
    axis(a.axes.col(i));
    axis(b.axes.col(i));
    for (int j = 0; j < 3; ++j) axis(a.axes.col(i).cross(b.axes.col(j)));
  }
  return depth;
}

// Both hips rolled inwards as far as they go, in zero gravity: the feet would pass through each
// other, and the collision between the legs stops them where they meet.
TEST_P(EngineTest, LegsCannotPassThroughEachOther) {
  const double thickness = Nao()->left_sole().box_size_m.z();
  auto deepest = [&](bool collide) {
    PhysicsOptions p;
    p.gravity_mps2 = 0.0;
    p.model = collide ? PhysicsModel::kCurrent : PhysicsModel::kStopsOnly;
    auto w = Make(p);
    auto q = gait::NeutralPosture();
    w->Place(q);
    q[Index(LegJoint::kLHipRoll)] = -0.38;
    q[Index(LegJoint::kRHipRoll)] = 0.38;
    w->SetTargets(q);
    double worst = -1.0;
    for (int i = 0; i < 500; ++i) {
      w->Step();
      const auto soles = w->Soles();
      worst = std::max(worst, Penetration(SoleBox(soles[0], thickness), SoleBox(soles[1], thickness)));
    }
    return worst;
  };
  EXPECT_LT(deepest(true), 0.005);  // MuJoCo's contacts are soft: 4 mm
  EXPECT_GT(deepest(false), 0.03);
}

// The engines weigh the robot as the URDF does (the cost of transport divides by its weight).
TEST_P(EngineTest, ReportsTheRobotsMass) {
  auto w = Make(PhysicsOptions{});
  EXPECT_NEAR(w->TotalMassKg(), Nao()->total_mass_kg(), 1e-6);
  EXPECT_NEAR(Nao()->total_mass_kg(), 5.305, 0.01);  // the V5's links (nao-h25 facts: 5.30535)
}

// The two engines' servos follow the same targets alike: robust.json's first 2 s of gait in zero
// gravity (no contact forces, so only the servo and the bodies' inertia act) leave the leg
// joints within 0.01 rad RMS of each other. MuJoCo's velocity actuator under the implicit
// integrator, used before, left them 0.14 rad apart.
// Standing still on both feet, the ground's normal forces on the soles carry the robot's
// weight (the mean over 0.2 s: one step's impulses are the solver's and vary from step to
// step), shared between the feet, at points on their soles, and the centre of pressure lies
// between the feet.
TEST_P(EngineTest, SoleContactsCarryTheWeight) {
  auto w = Make({});
  w->Place(gait::NeutralPosture());
  for (int k = 0; k < 500; ++k) w->Step();  // 1 s
  const int steps = 100;
  double total = 0.0, cop_y = 0.0, feet[2] = {0.0, 0.0};
  for (int s = 0; s < steps; ++s) {
    w->Step();
    const auto contacts = w->SoleContacts();
    const auto soles = w->Soles();
    for (std::size_t f = 0; f < 2; ++f) {
      for (const auto& c : contacts[f]) {
        feet[f] += c.normal_force_n / steps;
        total += c.normal_force_n / steps;
        cop_y += c.normal_force_n * c.point_m.y() / steps;
        EXPECT_NEAR(c.point_m.z(), 0.0, 0.002);
        double lo = 1e9, hi = -1e9;
        for (const auto& corner : soles[f].corners_m) lo = std::min(lo, corner.x()), hi = std::max(hi, corner.x());
        EXPECT_GE(c.point_m.x(), lo - 0.002);
        EXPECT_LE(c.point_m.x(), hi + 0.002);
      }
    }
  }
  const double weight = w->TotalMassKg() * 9.81;
  EXPECT_GT(feet[0], 0.3 * weight);
  EXPECT_GT(feet[1], 0.3 * weight);
  EXPECT_NEAR(total, weight, 0.05 * weight);
  EXPECT_LT(std::fabs(cop_y / total), 0.02);
}

TEST(EnginesAgree, JointsFollowTheSameTargetsAlike) {
  PhysicsOptions p;
  p.gravity_mps2 = 0.0;
  auto bullet = engines::MakeEngine(EngineKind::kBullet, *Nao(), p, ServoOptions{});
  auto mujoco = engines::MakeEngine(EngineKind::kMujoco, *Nao(), p, ServoOptions{});
  const auto pattern = gait::MakePattern(GenomeFile("robust.json"));
  bullet->Place(gait::NeutralPosture());
  mujoco->Place(gait::NeutralPosture());
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    const auto t = gait::BlendedTargets(pattern, k * 0.01, 1.0);
    bullet->SetTargets(t);
    mujoco->SetTargets(t);
    for (int s = 0; s < 5; ++s) {
      bullet->Step();
      mujoco->Step();
    }
    const auto qb = bullet->JointAngles(), qm = mujoco->JointAngles();
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
      if (Nao()->body_of_leg_joint()[j] <= 0) continue;
      sum += (qb[j] - qm[j]) * (qb[j] - qm[j]);
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(sum / n), 0.01);
}

// The explicit servo's torque for a joint is its inertia (the diagonal of the joint-space mass
// matrix) times the speed change over the step. Bullet sums each joint's subtree itself;
// MuJoCo takes the diagonal from its own mass matrix. One small target offset on one joint at a
// time, in zero gravity with no armature, so the subtree's inertia is all there is: the first
// step's torques agree to 1 % on every joint of the whole-body model.
TEST(EnginesAgree, ExplicitServoTorquesAgreeOnEveryJoint) {
  static const auto whole = SimModel::LoadFile(SimModel::DefaultUrdfPath(), Scope::kWholeBody);
  PhysicsOptions p;
  p.gravity_mps2 = 0.0;
  ServoOptions servo;
  servo.armature_kg_m2 = 0.0;
  const std::vector<double> posture = whole->Posture(gait::NeutralPosture());
  for (std::size_t b = 1; b < posture.size(); ++b) {
    double torque[2] = {0.0, 0.0};
    for (int e = 0; e < 2; ++e) {
      auto w = engines::MakeEngine(e == 0 ? EngineKind::kBullet : EngineKind::kMujoco, *whole, p, servo);
      w->Place(gait::NeutralPosture());
      std::vector<double> targets = posture;
      targets[b] += 2e-5;
      w->SetBodyTargets(targets);
      w->Step();
      torque[e] = w->BodyMotorTorques()[b];
    }
    EXPECT_GT(std::fabs(torque[1]), 0.0) << whole->tree().bodies[b].name;
    EXPECT_NEAR(torque[0], torque[1], 0.01 * std::fabs(torque[1])) << whole->tree().bodies[b].name;
  }
}

// The whole-body model (every revolute joint actuated) stands in both engines with its arms
// holding their posture; each body pose agrees with forward kinematics from the reported
// joint angles, and the feet's poses carry the sole corners the engine reports.
TEST_P(EngineTest, WholeBodyStandsAndReportsItsBodies) {
  static const auto whole = SimModel::LoadFile(SimModel::DefaultUrdfPath(), Scope::kWholeBody);
  auto w = engines::MakeEngine(GetParam(), *whole, PhysicsOptions{}, ServoOptions{});
  w->Place(gait::NeutralPosture());
  const std::vector<double> posture = whole->Posture(gait::NeutralPosture());
  w->SetBodyTargets(posture);
  for (int s = 0; s < 500; ++s) w->Step();
  EXPECT_GT(w->TorsoPose().translation().z(), 0.28);
  const auto q = w->BodyJointAngles();
  ASSERT_EQ(q.size(), whole->tree().bodies.size());
  const int shoulder = whole->BodyOfJoint("LShoulderPitch");
  ASSERT_GT(shoulder, 0);
  EXPECT_NEAR(q[static_cast<std::size_t>(shoulder)], HeldArmPosture().at("LShoulderPitch"), 0.05);
  const auto poses = w->BodyPoses();
  const auto fk = robot::ForwardKinematics(whole->tree(), poses[0], q);
  for (std::size_t b = 0; b < poses.size(); ++b) {
    EXPECT_LT((poses[b].translation() - fk[b].translation()).norm(), 1e-4) << whole->tree().bodies[b].name;
    EXPECT_LT((poses[b].linear() - fk[b].linear()).norm(), 1e-3) << whole->tree().bodies[b].name;
  }
  const auto soles = w->Soles();
  const auto corners = whole->left_sole().Corners();
  EXPECT_LT((poses[static_cast<std::size_t>(whole->left_sole().body)] * corners[0] - soles[0].corners_m[0]).norm(), 1e-6);
  // At rest: no torso speed to speak of.
  EXPECT_LT(w->TorsoLinearVelocity().norm(), 0.02);
  EXPECT_LT(w->TorsoAngularVelocity().norm(), 0.1);
}

// Set in motion by a push, the torso's reported velocity is the rate of change of its pose.
TEST_P(EngineTest, TorsoVelocityIsTheRateOfChangeOfItsPose) {
  PhysicsOptions p;
  p.gravity_mps2 = 0.0;
  auto w = Make(p);
  w->Place(gait::NeutralPosture());
  w->SetTorsoForce(20.0, -10.0);
  for (int s = 0; s < 50; ++s) w->Step();
  w->SetTorsoForce(0.0, 0.0);
  const Eigen::Isometry3d a = w->TorsoPose();
  const Eigen::Vector3d com_in_torso = Nao()->tree().bodies[0].inertial.com_m;
  const Eigen::Vector3d com_a = a * com_in_torso;
  w->Step();
  const Eigen::Isometry3d b = w->TorsoPose();
  const Eigen::Vector3d fd = (b * com_in_torso - com_a) / p.time_step_s;
  EXPECT_GT(fd.norm(), 0.05);
  EXPECT_LT((w->TorsoLinearVelocity() - fd).norm(), 0.02 * fd.norm() + 1e-3);
}

INSTANTIATE_TEST_SUITE_P(BothEngines, EngineTest, ::testing::Values(EngineKind::kBullet, EngineKind::kMujoco), Name);

}  // namespace
}  // namespace evogait::sim
