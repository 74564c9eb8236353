#include "evogait/engines/bullet_world.h"

#include "evogait/sim/servo.h"

#include <algorithm>
#include <cmath>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <Eigen/Eigenvalues>
#include <string>

#ifndef BT_MULTIBODY_HAS_JOINT_ARMATURE
#error \
    "Bullet without the joint armature: build against third_party/bullet (fetch.sh, armature.patch)"
#endif

#include "evogait/common/error.h"
#include <btBulletDynamicsCommon.h>

namespace evogait::bullet {
using namespace evogait::sim;  // the engine-neutral types this engine implements
namespace {

// Collision groups: the ground touches the soles only; each leg touches the other leg.
constexpr int kGroundGroup = 1;
constexpr int kRobotGroup = 2;
constexpr int kLeftLegGroup = 4;
constexpr int kRightLegGroup = 8;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }
btQuaternion ToBt(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond q(r);
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}
btTransform ToBt(const Eigen::Isometry3d& t) {
  return btTransform(ToBt(Eigen::Matrix3d(t.linear())), ToBt(Eigen::Vector3d(t.translation())));
}
Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Quaterniond ToEigen(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Eigen::Matrix3d ToEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r(a, b) = m[a][b];
  return r;
}

// The principal frame of a body's inertia: rotation R (columns = principal axes, right-handed)
// and the diagonal inertia in it. Bullet multibody links take a diagonal inertia in the link's
// own (centre-of-mass) frame, so every body is simulated in its principal frame.
struct Principal {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d diagonal;
};
Principal PrincipalFrame(const Eigen::Matrix3d& inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(inertia);
  Principal p{es.eigenvectors(), es.eigenvalues()};
  if (p.rotation.determinant() < 0) p.rotation.col(2) *= -1.0;
  return p;
}

}  // namespace

struct BulletWorld::Impl {
  const SimModel& model;
  PhysicsOptions physics;
  ServoOptions servo;
  // Bullet objects, declared in construction order (destroyed in reverse).
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btBoxShape> ground_shape;
  std::unique_ptr<btRigidBody> ground;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCompoundShape>> compounds;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // index = body - 1; kConstraint only
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> stops;
  std::vector<Eigen::Isometry3d> com_in_body;  // principal COM frame in each body's frame
  std::vector<double> targets;                 // index = body
  std::vector<double> torques_n_m;  // index = body - 1: kExplicit's torques_n_m of the last step
  std::vector<DcJointServo> dc;     // index = body - 1: the nao-dc model's joints
  btVector3 torso_force{0, 0, 0};
  // kExplicit's joint-space inertia diagonal, per joint (index = body - 1); scratch per step.
  std::vector<double> joint_inertia_kg_m2;
  std::vector<Eigen::Matrix3d>
      sub_inertia_kg_m2;  // index = body: the subtree's inertia about the origin
  std::vector<Eigen::Vector3d> sub_moment_kg_m;  // the subtree's first moment of mass
  std::vector<double> sub_mass_kg;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;

  Impl(const SimModel& m, const PhysicsOptions& p, const ServoOptions& s)
      : model(m), physics(p), servo(s) {}

  ~Impl() {
    for (auto& motor : motors) world.removeMultiBodyConstraint(motor.get());
    for (auto& stop : stops) world.removeMultiBodyConstraint(stop.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (body) world.removeMultiBody(body.get());
    if (ground) world.removeRigidBody(ground.get());
  }

  void Build();
  void JointInertias();
  btCompoundShape* MakeShape(const robot::Body& b, const Eigen::Isometry3d& com);
  // The servo torque of body b's joint in the last step.
  double JointTorque(int b) const {
    const auto i = static_cast<std::size_t>(b - 1);
    if (ModeOf(servo.model) == ServoMode::kExplicit) return torques_n_m[i];
    return double(motors[i]->getAppliedImpulse(0)) / physics.time_step_s;
  }
  void SyncTransforms() {
    body->forwardKinematics(scratch_q, scratch_m);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  }
};

btCompoundShape* BulletWorld::Impl::MakeShape(const robot::Body& b, const Eigen::Isometry3d& com) {
  auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(b.collisions.size()));
  if (b.collisions.empty()) {
    // A body with no geometry of its own (a hip yaw-pitch link in the whole-body model) still
    // needs a collider, or Bullet would not solve its motor: a 1 mm sphere, which touches
    // nothing (empty mask).
    auto dot = std::make_unique<btSphereShape>(btScalar(0.001));
    compound->addChildShape(btTransform::getIdentity(), dot.get());
    shapes.push_back(std::move(dot));
    compounds.push_back(std::move(compound));
    return compounds.back().get();
  }
  for (const auto& c : b.collisions) {
    std::unique_ptr<btCollisionShape> shape;
    switch (c.type) {
      case robot::ShapeType::kBox:
        shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(c.box_size_m / 2.0)));
        break;
      case robot::ShapeType::kSphere:
        shape = std::make_unique<btSphereShape>(btScalar(c.radius_m));
        break;
      case robot::ShapeType::kCylinder:
        shape = std::make_unique<btCylinderShapeZ>(
            btVector3(btScalar(c.radius_m), btScalar(c.radius_m), btScalar(c.length_m / 2.0)));
        break;
    }
    compound->addChildShape(ToBt(com.inverse() * c.pose), shape.get());
    shapes.push_back(std::move(shape));
  }
  compounds.push_back(std::move(compound));
  return compounds.back().get();
}

void BulletWorld::Impl::Build() {
  const Eigen::Vector3d gravity = sim::GravityVector(physics);  // a slope tilts it
  world.setGravity(btVector3(btScalar(gravity.x()), btScalar(gravity.y()), btScalar(gravity.z())));
  auto& info = world.getSolverInfo();
  info.m_numIterations = physics.solver_iterations;
  // Without two friction directions, friction on flat ground acts along one world axis only.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  // Ground: a large static box whose top face is z = 0 (box-box contacts give several points).
  ground_shape = std::make_unique<btBoxShape>(btVector3(50, 50, 0.5));
  btRigidBody::btRigidBodyConstructionInfo gi(0, nullptr, ground_shape.get());
  gi.m_startWorldTransform.setIdentity();
  gi.m_startWorldTransform.setOrigin(btVector3(0, 0, -0.5));
  gi.m_friction = 1.0;  // Bullet multiplies the two frictions: the robot side sets the value
  gi.m_restitution = 0.0;
  ground = std::make_unique<btRigidBody>(gi);
  world.addRigidBody(ground.get(), kGroundGroup, kRobotGroup);  // the soles are in kRobotGroup

  const auto& bodies = model.tree().bodies;
  const int links = static_cast<int>(bodies.size()) - 1;
  auto mass_scale = [&](std::size_t i) {
    return i < physics.body_mass_scale.size() ? physics.body_mass_scale[i] : 1.0;
  };
  com_in_body.resize(bodies.size());
  std::vector<Principal> principal(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    principal[i] = PrincipalFrame(bodies[i].inertial.inertia_about_com_kg_m2);
    com_in_body[i].setIdentity();
    com_in_body[i].linear() = principal[i].rotation;
    com_in_body[i].translation() = bodies[i].inertial.com_m;
  }
  body = std::make_unique<btMultiBody>(links, btScalar(bodies[0].inertial.mass_kg * mass_scale(0)),
                                       ToBt(Eigen::Vector3d(principal[0].diagonal * mass_scale(0))), false, false);
  for (int i = 1; i <= links; ++i) {
    const auto& b = bodies[static_cast<std::size_t>(i)];
    const auto p = static_cast<std::size_t>(b.parent);
    const Eigen::Isometry3d& parent_com = com_in_body[p];
    const Eigen::Isometry3d& this_com = com_in_body[static_cast<std::size_t>(i)];
    // This body's COM frame expressed in the parent's COM frame at q = 0.
    const Eigen::Isometry3d parent_com_to_this_com = parent_com.inverse() * b.joint_in_parent * this_com;
    const Eigen::Vector3d pivot_in_parent_com = parent_com.inverse() * b.joint_in_parent.translation();
    const Eigen::Vector3d pivot_to_com_in_this = this_com.linear().transpose() * this_com.translation();
    const Eigen::Vector3d axis_in_this = this_com.linear().transpose() * b.axis;
    const double scale = mass_scale(static_cast<std::size_t>(i));
    body->setupRevolute(i - 1, btScalar(b.inertial.mass_kg * scale),
                        ToBt(Eigen::Vector3d(principal[static_cast<std::size_t>(i)].diagonal * scale)),
                        b.parent - 1, ToBt(Eigen::Matrix3d(parent_com_to_this_com.linear().transpose())),
                        ToBt(axis_in_this), ToBt(pivot_in_parent_com), ToBt(pivot_to_com_in_this), true);
  }
  for (int i = 0; i < links; ++i)
    body->getLink(i).m_jointArmature = btScalar(JointArmature(model.limits()[static_cast<std::size_t>(i + 1)], servo));
  body->finalizeMultiDof();
  body->setLinearDamping(0);
  body->setAngularDamping(0);
  // Self-collision is filtered by groups below: only one leg against the other.
  body->setHasSelfCollision(LegCollisions(physics));
  body->setCanSleep(false);
  world.addMultiBody(body.get());

  for (int i = 0; i <= links; ++i) {
    const auto& b = bodies[static_cast<std::size_t>(i)];
    btCompoundShape* shape = MakeShape(b, com_in_body[static_cast<std::size_t>(i)]);
    auto col = std::make_unique<btMultiBodyLinkCollider>(body.get(), i - 1);
    col->setCollisionShape(shape);
    const bool foot = i == model.left_sole().body || i == model.right_sole().body;
    col->setFriction(btScalar(foot ? physics.foot_friction : physics.body_friction));
    col->setRestitution(0);
    // Only the soles touch the ground. A trial ends at a fall (torso low or tilted) before any
    // other part would touch it, and without knee or hand contacts an optimiser cannot exploit
    // kneeling. The legs' bodies (thighs, shins, feet) touch the other leg's. The other
    // colliders stay in the world with an empty mask: Bullet assigns motor constraints to
    // islands through their links' colliders, so every moving body keeps one.
    const LegSide side = model.leg_side()[static_cast<std::size_t>(i)];
    int group = kRobotGroup;
    int mask = foot ? kGroundGroup : 0;
    if (LegCollisions(physics) && side != LegSide::kNone && !b.collisions.empty()) {
      group = side == LegSide::kLeft ? kLeftLegGroup : kRightLegGroup;
      mask |= side == LegSide::kLeft ? kRightLegGroup : kLeftLegGroup;
    }
    if (foot) group |= kRobotGroup;
    world.addCollisionObject(col.get(), group, mask);
    if (i == 0) {
      body->setBaseCollider(col.get());
    } else {
      body->getLink(i - 1).m_collider = col.get();
    }
    colliders.push_back(std::move(col));
  }

  targets.assign(bodies.size(), 0.0);
  torques_n_m.assign(static_cast<std::size_t>(links), 0.0);
  joint_inertia_kg_m2.assign(static_cast<std::size_t>(links), 0.0);
  if (servo.model == ServoModel::kNaoDc) dc = MakeDcJointServos(model, servo);
  sub_inertia_kg_m2.resize(bodies.size());
  sub_moment_kg_m.resize(bodies.size());
  sub_mass_kg.resize(bodies.size());
  if (ModeOf(servo.model) == ServoMode::kConstraint) motors.resize(static_cast<std::size_t>(links));
  for (int i = 1; i <= links; ++i) {
    const auto& lim = model.limits()[static_cast<std::size_t>(i)];
    if (ModeOf(servo.model) == ServoMode::kConstraint) {
      const double max_impulse = ServoTorqueRange(lim, servo, 0.0).upper_n_m * physics.time_step_s;
      auto motor = std::make_unique<btMultiBodyJointMotor>(body.get(), i - 1, btScalar(0),
                                                           btScalar(max_impulse));
      world.addMultiBodyConstraint(motor.get());
      motors[static_cast<std::size_t>(i - 1)] = std::move(motor);
    }
    if (HardStops(physics)) {
      auto stop = std::make_unique<btMultiBodyJointLimitConstraint>(body.get(), i - 1, btScalar(lim.lower_rad),
                                                                    btScalar(lim.upper_rad));
      world.addMultiBodyConstraint(stop.get());
      stops.push_back(std::move(stop));
    }
  }
}

// Each joint's entry on the diagonal of the joint-space mass matrix: the inertia of the bodies
// beyond it about its axis (composite-rigid-body), plus its armature. The subtrees are summed
// leaves first (bodies are numbered parents first) as mass, first moment and inertia about the
// world origin; each joint then moves its subtree's inertia to its own pivot. The poses are the
// links' cached transforms, which Bullet refreshes before it integrates the positions, so the
// inertia is that of the pose one step old, as MuJoCo's mass matrix in its backend is.
void BulletWorld::Impl::JointInertias() {
  const int links = body->getNumLinks();
  for (int k = links; k >= 1; --k) {
    const auto kb = static_cast<std::size_t>(k);
    const btMultibodyLink& link = body->getLink(k - 1);
    const btTransform& t = link.m_cachedWorldTransform;
    const Eigen::Matrix3d r = ToEigen(t.getBasis());
    const Eigen::Vector3d d = ToEigen(link.m_inertiaLocal);
    const Eigen::Vector3d c = ToEigen(t.getOrigin());
    const double m = link.m_mass;
    sub_mass_kg[kb] = m;
    sub_moment_kg_m[kb] = m * c;
    sub_inertia_kg_m2[kb] = r * d.asDiagonal() * r.transpose() +
                            m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  for (int k = links; k >= 1; --k) {
    const auto kb = static_cast<std::size_t>(k);
    const auto p = static_cast<std::size_t>(model.tree().bodies[kb].parent);
    if (p == 0) continue;
    sub_mass_kg[p] += sub_mass_kg[kb];
    sub_moment_kg_m[p] += sub_moment_kg_m[kb];
    sub_inertia_kg_m2[p] += sub_inertia_kg_m2[kb];
  }
  for (int k = 1; k <= links; ++k) {
    const auto kb = static_cast<std::size_t>(k);
    const btMultibodyLink& link = body->getLink(k - 1);
    const btTransform& t = link.m_cachedWorldTransform;
    const Eigen::Vector3d a = ToEigen(t.getBasis() * link.getAxisTop(0)).normalized();
    const Eigen::Vector3d p =
        ToEigen(t.getOrigin() - t.getBasis() * link.m_dVector);  // pivot to COM
    // Parallel axis from the origin to p: I_p = I_O + (M |p|^2 - 2 h.p) 1 - (M p p^T - h p^T - p
    // h^T).
    const double mass = sub_mass_kg[kb];
    const Eigen::Vector3d& h = sub_moment_kg_m[kb];
    const Eigen::Matrix3d ip =
        sub_inertia_kg_m2[kb] +
        (mass * p.squaredNorm() - 2.0 * h.dot(p)) * Eigen::Matrix3d::Identity() -
        (mass * p * p.transpose() - h * p.transpose() - p * h.transpose());
    joint_inertia_kg_m2[kb - 1] = a.dot(ip * a) + JointArmature(model.limits()[kb], servo);
  }
}

BulletWorld::BulletWorld(const SimModel& model, const PhysicsOptions& physics,
                           const ServoOptions& servo)
    : impl_(std::make_unique<Impl>(model, physics, servo)) {
  impl_->Build();
}

BulletWorld::~BulletWorld() = default;

void BulletWorld::Place(const gait::LegTargets& posture_rad) {
  auto& im = *impl_;
  const auto& bodies = im.model.tree().bodies;
  const std::vector<double> q = im.model.Posture(posture_rad);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = PlacementHeight(im.model, q);
  const Eigen::Isometry3d base_com = base * im.com_in_body[0];
  im.body->setBasePos(ToBt(Eigen::Vector3d(base_com.translation())));
  im.body->setWorldToBaseRot(ToBt(Eigen::Matrix3d(base_com.linear().transpose())));
  im.body->setBaseVel(btVector3(0, 0, 0));
  im.body->setBaseOmega(btVector3(0, 0, 0));
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    im.body->setJointPos(static_cast<int>(i) - 1, btScalar(q[i]));
    im.body->setJointVel(static_cast<int>(i) - 1, 0);
    im.targets[i] = q[i];
  }
  im.SyncTransforms();
}

void BulletWorld::SetTargets(const gait::LegTargets& targets_rad) {
  auto& im = *impl_;
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
    const int b = im.model.body_of_leg_joint()[j];
    if (b > 0) im.targets[static_cast<std::size_t>(b)] = ClipToLimits(targets_rad[j], im.model.limits()[static_cast<std::size_t>(b)]);
  }
}

void BulletWorld::Step() {
  auto& im = *impl_;
  const int links = im.body->getNumLinks();
  if (im.servo.model == ServoModel::kIdeal) im.JointInertias();
  for (int i = 0; i < links; ++i) {
    const auto b = static_cast<std::size_t>(i + 1);
    const double q = im.body->getJointPos(i);
    const double w = im.body->getJointVel(i);
    const auto& lim = im.model.limits()[b];
    if (im.servo.model == ServoModel::kNaoDc) {  // the Nao's board, motor and gears (servo.h)
      const double tau = im.dc[b - 1].Torque(im.targets[b], q, w, im.physics.time_step_s);
      im.torques_n_m[b - 1] = tau;
      im.body->addJointTorque(i, btScalar(tau));
      continue;
    }
    const double v = ServoVelocityCommand(im.targets[b], q, im.servo.position_gain_per_s, lim);
    if (ModeOf(im.servo.model) == ServoMode::kExplicit) {
      // The torque that reaches the commanded speed within the step (or the servo's response
      // time, if longer) for the joint's own inertia, inside the motor's range, as the MuJoCo
      // engine does.
      const double tau =
          ExplicitServoTorque(im.joint_inertia_kg_m2[b - 1], w, v,
                              ServoTorqueRange(lim, im.servo, w), im.servo, im.physics.time_step_s);
      im.torques_n_m[b - 1] = tau;
      im.body->addJointTorque(i, btScalar(tau));
      continue;
    }
    im.motors[b - 1]->setVelocityTarget(btScalar(v), 1);
    // Bullet's motor row takes one symmetric bound: the end of the torque range on the side
    // the command drives towards.
    im.motors[b - 1]->setMaxAppliedImpulse(
        btScalar(ServoTorqueBound(lim, im.servo, w, v) * im.physics.time_step_s));
  }
  if (!im.torso_force.isZero()) im.body->addBaseForce(im.torso_force);
  im.world.stepSimulation(btScalar(im.physics.time_step_s), 0, btScalar(im.physics.time_step_s));
  time_s_ += im.physics.time_step_s;
}

Eigen::Isometry3d BulletWorld::TorsoPose() const {
  const auto& im = *impl_;
  Eigen::Isometry3d com = Eigen::Isometry3d::Identity();
  com.translation() = ToEigen(im.body->getBasePos());
  com.linear() = ToEigen(im.body->getWorldToBaseRot()).toRotationMatrix().transpose();
  return com * im.com_in_body[0].inverse();
}

gait::LegTargets BulletWorld::JointAngles() const {
  const auto& im = *impl_;
  return PerLegJoint(im.model, [&](int b) { return double(im.body->getJointPos(b - 1)); });
}

gait::LegTargets BulletWorld::JointSpeeds() const {
  const auto& im = *impl_;
  return PerLegJoint(im.model, [&](int b) { return double(im.body->getJointVel(b - 1)); });
}

gait::LegTargets BulletWorld::MotorTorques() const {
  const auto& im = *impl_;
  if (time_s_ == 0.0)
    return gait::LegTargets{};  // no step yet (the motor rows exist from the first)
  return PerLegJoint(im.model, [&](int b) { return im.JointTorque(b); });
}

double BulletWorld::TotalMassKg() const {
  const auto& im = *impl_;
  double m = im.body->getBaseMass();
  for (int i = 0; i < im.body->getNumLinks(); ++i) m += im.body->getLinkMass(i);
  return m;
}

void BulletWorld::SetBodyTargets(const std::vector<double>& targets_rad) {
  auto& im = *impl_;
  const std::size_t n = std::min(targets_rad.size(), im.targets.size());
  for (std::size_t b = 1; b < n; ++b) im.targets[b] = ClipToLimits(targets_rad[b], im.model.limits()[b]);
}

std::vector<double> BulletWorld::BodyJointAngles() const {
  const auto& im = *impl_;
  std::vector<double> out(im.targets.size(), 0.0);
  for (std::size_t b = 1; b < out.size(); ++b) out[b] = im.body->getJointPos(static_cast<int>(b) - 1);
  return out;
}

std::vector<double> BulletWorld::BodyJointSpeeds() const {
  const auto& im = *impl_;
  std::vector<double> out(im.targets.size(), 0.0);
  for (std::size_t b = 1; b < out.size(); ++b) out[b] = im.body->getJointVel(static_cast<int>(b) - 1);
  return out;
}

std::vector<double> BulletWorld::BodyMotorTorques() const {
  const auto& im = *impl_;
  std::vector<double> out(im.targets.size(), 0.0);
  if (time_s_ == 0.0) return out;  // no step yet (the motor rows exist from the first)
  for (std::size_t b = 1; b < out.size(); ++b) out[b] = im.JointTorque(static_cast<int>(b));
  return out;
}

std::vector<Eigen::Isometry3d> BulletWorld::BodyPoses() const {
  const auto& im = *impl_;
  std::vector<Eigen::Isometry3d> out(im.targets.size(), Eigen::Isometry3d::Identity());
  out[0] = TorsoPose();
  for (std::size_t b = 1; b < out.size(); ++b) {
    const btTransform& com = im.body->getLink(static_cast<int>(b) - 1).m_cachedWorldTransform;
    Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
    c.translation() = ToEigen(com.getOrigin());
    c.linear() = ToEigen(com.getRotation()).toRotationMatrix();
    out[b] = c * im.com_in_body[b].inverse();
  }
  return out;
}

Eigen::Vector3d BulletWorld::TorsoLinearVelocity() const { return ToEigen(impl_->body->getBaseVel()); }

Eigen::Vector3d BulletWorld::TorsoAngularVelocity() const { return ToEigen(impl_->body->getBaseOmega()); }

void BulletWorld::SetTorsoForce(double fx_n, double fy_n) {
  impl_->torso_force = btVector3(btScalar(fx_n), btScalar(fy_n), 0);
}

std::array<BulletWorld::SoleState, 2> BulletWorld::Soles() const {
  const auto& im = *impl_;
  std::array<SoleState, 2> out{};
  int k = 0;
  for (const Sole* s : {&im.model.left_sole(), &im.model.right_sole()}) {
    const btTransform& com = im.body->getLink(s->body - 1).m_cachedWorldTransform;
    const Eigen::Isometry3d to_com = im.com_in_body[static_cast<std::size_t>(s->body)].inverse();
    SoleState& state = out[static_cast<std::size_t>(k++)];
    const auto corners = s->Corners();
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const btVector3 w = com * ToBt(Eigen::Vector3d(to_com * corners[c]));
      state.corners_m[c] = Eigen::Vector3d(w.x(), w.y(), w.z());
    }
  }
  return out;
}

// The normal impulse the solver applied at each contact point of a sole's collider over the
// last step, over the step: the point's normal force.
std::array<std::vector<sim::Engine::ContactPoint>, 2> BulletWorld::SoleContacts() const {
  auto& im = *impl_;
  std::array<std::vector<ContactPoint>, 2> out;
  const int feet[2] = {im.model.left_sole().body - 1, im.model.right_sole().body - 1};
  btDispatcher* d = im.world.getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    for (int side = 0; side < 2; ++side) {
      const btCollisionObject* robot = side == 0 ? pm->getBody0() : pm->getBody1();
      const btCollisionObject* other = side == 0 ? pm->getBody1() : pm->getBody0();
      if (other != im.ground.get()) continue;
      const auto* link = btMultiBodyLinkCollider::upcast(robot);
      if (!link) continue;
      for (int k = 0; k < 2; ++k) {
        if (link->m_link != feet[k]) continue;
        for (int c = 0; c < pm->getNumContacts(); ++c) {
          const btManifoldPoint& p = pm->getContactPoint(c);
          if (p.getAppliedImpulse() <= 0.0f) continue;  // a point within the contact margin carries force too
          const btVector3 w = side == 0 ? p.getPositionWorldOnA() : p.getPositionWorldOnB();
          out[static_cast<std::size_t>(k)].push_back(
              {Eigen::Vector3d(w.x(), w.y(), w.z()), p.getAppliedImpulse() / im.physics.time_step_s});
        }
      }
    }
  }
  return out;
}

}  // namespace evogait::bullet
