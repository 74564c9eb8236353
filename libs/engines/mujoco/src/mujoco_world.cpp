#include "evogait/engines/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>

#include "evogait/common/error.h"
#include "evogait/sim/servo.h"

namespace evogait::mujoco {
namespace {

using sim::SimModel;

// The servo is a torque motor whose torque is computed every step (Step()): the torque that
// reaches the commanded speed within the step, clipped to the motor's range. An earlier version
// used MuJoCo's velocity actuator (kv = 200 N·m·s/rad) with the implicit integrator; MuJoCo
// 2.2 then also applies kv as implicit joint damping when the force is clamped, so the joints
// lagged their targets by 0.14 rad RMS against Bullet's under the same targets, even in zero
// gravity, and every evolved gait fell (docs/notes/physics-history.md). With this motor the two engines'
// joints agree to 0.003 rad RMS.
// The actuated joints' rotor inertia (armature) is the servo options' armature_kg_m2, set per
// world on its copy of the compiled model. Without it, MuJoCo's stiff servos on the light
// feet chatter against the soft contacts (docs/concepts/actuators.md).

// Time constant of the joint limits' constraint (s): MuJoCo's default, 0.02 s, let the knee of a
// robot folding under its own weight pass its limit by 0.19 rad; at 0.004 s (twice the default
// step, the stiffest MuJoCo advises) the limits hold like Bullet's (docs/concepts/engines.md).
constexpr double kLimitTimeConstS = 0.004;

// Time constant of the contacts between the legs (s): at MuJoCo's default, 0.02 s, the feet
// pressed together by the hip servos sank 1.6 cm into each other; at 0.004 s they hold.
constexpr double kLegContactTimeConstS = 0.004;

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

std::string Quat(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond q(r);
  q.normalize();
  std::ostringstream s;
  s.precision(17);
  s << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return s.str();
}

// Names of each leg's collision geoms, for the contact pairs between the legs.
struct LegGeoms {
  std::vector<std::string> left, right;
};

void WriteBody(const SimModel& m, int i, const std::vector<std::vector<int>>& children, std::ostringstream& x,
               LegGeoms& legs) {
  const auto& b = m.tree().bodies[static_cast<std::size_t>(i)];
  const Eigen::Isometry3d frame = i == 0 ? Eigen::Isometry3d::Identity() : b.joint_in_parent;
  x << "<body name=\"b" << i << "\" pos=\"" << Vec(frame.translation()) << "\" quat=\"" << Quat(frame.linear())
    << "\">\n";
  if (i == 0) {
    x << "<freejoint name=\"base\"/>\n";
  } else {
    const auto& lim = m.limits()[static_cast<std::size_t>(i)];
    x << "<joint name=\"j" << i << "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" << Vec(b.axis)
      << "\" limited=\"true\" range=\"" << lim.lower_rad << " " << lim.upper_rad << "\"/>\n";
  }
  const Eigen::Matrix3d& I = b.inertial.inertia_about_com_kg_m2;
  std::ostringstream inertia;
  inertia.precision(17);
  inertia << I(0, 0) << " " << I(1, 1) << " " << I(2, 2) << " " << I(0, 1) << " " << I(0, 2) << " " << I(1, 2);
  std::ostringstream mass;
  mass.precision(17);
  mass << b.inertial.mass_kg;
  x << "<inertial pos=\"" << Vec(b.inertial.com_m) << "\" mass=\"" << mass.str() << "\" fullinertia=\"" << inertia.str()
    << "\"/>\n";
  // Collision geometry: the soles touch the floor (contype/conaffinity), and every leg body
  // touches the other leg's through explicit contact pairs (written after the bodies). The torso,
  // arms and head touch nothing.
  const sim::LegSide side = m.leg_side()[static_cast<std::size_t>(i)];
  for (std::size_t k = 0; k < b.collisions.size(); ++k) {
    const auto& c = b.collisions[k];
    const bool sole = (i == m.left_sole().body || i == m.right_sole().body) && c.type == robot::ShapeType::kBox &&
                      c.pose.isApprox(i == m.left_sole().body ? m.left_sole().box_pose : m.right_sole().box_pose);
    if (!sole && side == sim::LegSide::kNone) continue;
    const std::string name = (sole ? "sole" : "leg") + std::to_string(i) + "_" + std::to_string(k);
    if (side == sim::LegSide::kLeft) legs.left.push_back(name);
    if (side == sim::LegSide::kRight) legs.right.push_back(name);
    x << "<geom name=\"" << name << "\" pos=\"" << Vec(c.pose.translation()) << "\" quat=\"" << Quat(c.pose.linear())
      << "\" contype=\"0\" conaffinity=\"" << (sole ? 1 : 0) << "\" condim=\"3\" ";
    switch (c.type) {
      case robot::ShapeType::kBox:
        x << "type=\"box\" size=\"" << Vec(c.box_size_m / 2.0) << "\"";
        break;
      case robot::ShapeType::kSphere:
        x << "type=\"sphere\" size=\"" << c.radius_m << "\"";
        break;
      case robot::ShapeType::kCylinder:
        x << "type=\"cylinder\" size=\"" << c.radius_m << " " << c.length_m / 2.0 << "\"";
        break;
    }
    x << "/>\n";
  }
  for (int c : children[static_cast<std::size_t>(i)]) WriteBody(m, c, children, x, legs);
  x << "</body>\n";
}

// Compiled models, one per MJCF text (the same SimModel always gives the same text). mj_loadXML
// is not reentrant, so compiling is serialised; copies for trials are made without the lock.
std::shared_ptr<const mjModel> Compiled(const std::string& xml) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const mjModel>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(xml);
  if (it != cache.end()) return it->second;
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, "evogait.xml", static_cast<int>(xml.size())) != 0)
    throw Error(ErrorCode::kInternal, "mujoco: cannot make the model file");
  const int f = mj_findFileVFS(&vfs, "evogait.xml");
  std::memcpy(vfs.filedata[f], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("evogait.xml", &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m) throw Error(ErrorCode::kInternal, std::string("mujoco: the model does not compile: ") + error);
  std::shared_ptr<const mjModel> shared(m, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
  if (cache.size() > 16) cache.clear();
  cache[xml] = shared;
  return shared;
}

class MujocoWorld : public sim::Engine {
 public:
  MujocoWorld(const SimModel& model, const sim::PhysicsOptions& physics, const sim::ServoOptions& servo)
      : model_(model), servo_(servo) {
    const auto compiled = Compiled(MujocoModelXml(model, sim::LegCollisions(physics)));
    m_ = mj_copyModel(nullptr, compiled.get());
    if (!m_) throw Error(ErrorCode::kInternal, "mujoco: cannot copy the model");
    m_->opt.timestep = physics.time_step_s;
    m_->opt.iterations = physics.solver_iterations;
    // MuJoCo numbers bodies and joints depth first; the tree numbers them parents first. Map
    // each tree body to its MuJoCo body, qpos and dof addresses (actuator a drives body a + 1).
    const auto nbodies = model.tree().bodies.size();
    mj_body_.assign(nbodies, 0);
    qpos_.assign(nbodies, 0);
    dof_.assign(nbodies, 0);
    for (std::size_t i = 0; i < nbodies; ++i) {
      const std::string name = std::string("b").append(std::to_string(i));
      mj_body_[i] = mj_name2id(m_, mjOBJ_BODY, name.c_str());
      if (mj_body_[i] < 0) throw Error(ErrorCode::kInternal, "mujoco: no body " + name);
      if (i == 0) continue;
      const std::string joint = std::string("j").append(std::to_string(i));
      const int j = mj_name2id(m_, mjOBJ_JOINT, joint.c_str());
      if (j < 0) throw Error(ErrorCode::kInternal, "mujoco: no joint " + joint);
      qpos_[i] = m_->jnt_qposadr[j];
      dof_[i] = m_->jnt_dofadr[j];
    }
    const Eigen::Vector3d gravity = sim::GravityVector(physics);  // a slope tilts it
    for (int k = 0; k < 3; ++k) m_->opt.gravity[k] = gravity[k];
    for (int g = 0; g < m_->ngeom; ++g) {
      m_->geom_friction[3 * g] = physics.foot_friction;
    }
    for (int p = 0; p < m_->npair; ++p) m_->pair_friction[5 * p] = m_->pair_friction[5 * p + 1] = physics.body_friction;
    if (!sim::HardStops(physics))
      for (int j = 0; j < m_->njnt; ++j) m_->jnt_limited[j] = 0;
    for (int v = 0; v < m_->nv; ++v) m_->dof_armature[v] = 0.0;  // the free base has no motor
    for (std::size_t b = 1; b < nbodies; ++b)
      m_->dof_armature[dof_[b]] = sim::JointArmature(model.limits()[b], servo);
    const int bodies = static_cast<int>(model.tree().bodies.size());
    for (int i = 0; i < bodies; ++i) {
      const double s = static_cast<std::size_t>(i) < physics.body_mass_scale.size() ? physics.body_mass_scale[static_cast<std::size_t>(i)] : 1.0;
      const int mb = mj_body_[static_cast<std::size_t>(i)];
      m_->body_mass[mb] *= s;
      for (int k = 0; k < 3; ++k) m_->body_inertia[3 * mb + k] *= s;
    }
    for (int a = 0; a < m_->nu; ++a) {
      const auto& lim = model.limits()[static_cast<std::size_t>(a + 1)];
      auto range = sim::ServoTorqueRange(lim, servo, 0.0);
      if (servo.model == sim::ServoModel::kNaoDc) {  // its own line limits the torque (servo.h)
        const double most = lim.stall_torque_n_m * servo.effort_scale + servo.coulomb_friction_n_m +
                            servo.viscous_friction_n_m_s * 10.0 * lim.no_load_speed_rad_per_s;
        range = {-most, most};
      }
      m_->actuator_forcerange[2 * a] = range.lower_n_m;
      m_->actuator_forcerange[2 * a + 1] = range.upper_n_m;
    }
    if (servo.model == sim::ServoModel::kNaoDc) dc_ = sim::MakeDcJointServos(model, servo);
    d_ = mj_makeData(m_);
    if (!d_) throw Error(ErrorCode::kInternal, "mujoco: cannot make the data");
    targets_.assign(static_cast<std::size_t>(bodies), 0.0);
  }
  ~MujocoWorld() override {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  void Place(const gait::LegTargets& posture_rad) override {
    const auto& bodies = model_.tree().bodies;
    const std::vector<double> q = model_.Posture(posture_rad);
    mj_resetData(m_, d_);
    d_->qpos[0] = 0.0;
    d_->qpos[1] = 0.0;
    d_->qpos[2] = sim::PlacementHeight(model_, q);
    d_->qpos[3] = 1.0;
    d_->qpos[4] = d_->qpos[5] = d_->qpos[6] = 0.0;
    for (std::size_t i = 1; i < bodies.size(); ++i) {
      d_->qpos[qpos_[i]] = q[i];
      targets_[i] = q[i];
    }
    mj_forward(m_, d_);
    time_s_ = 0.0;
  }

  void SetTargets(const gait::LegTargets& targets_rad) override {
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
      const int b = model_.body_of_leg_joint()[j];
      if (b > 0)
        targets_[static_cast<std::size_t>(b)] =
            sim::ClipToLimits(targets_rad[j], model_.limits()[static_cast<std::size_t>(b)]);
    }
  }

  void Step() override {
    for (int a = 0; a < m_->nu; ++a) {
      const auto b = static_cast<std::size_t>(a + 1);
      const auto& lim = model_.limits()[b];
      if (servo_.model == sim::ServoModel::kNaoDc) {  // the Nao's board, motor and gears (servo.h)
        d_->ctrl[a] = dc_[b - 1].Torque(targets_[b], d_->qpos[qpos_[b]], d_->qvel[dof_[b]], m_->opt.timestep);
        continue;
      }
      const double v = sim::ServoVelocityCommand(targets_[b], d_->qpos[qpos_[b]], servo_.position_gain_per_s, lim);
      const double w = d_->qvel[dof_[b]];
      const auto range = sim::ServoTorqueRange(lim, servo_, w);
      m_->actuator_forcerange[2 * a] = range.lower_n_m;
      m_->actuator_forcerange[2 * a + 1] = range.upper_n_m;
      // The torque that brings the joint to the commanded speed within this step (or the
      // servo's response time, if longer), given its own inertia (the diagonal of the
      // joint-space mass matrix, armature included), inside the motor's range: what Bullet's
      // explicit servo gives.
      const double inertia = d_->qM[m_->dof_Madr[dof_[b]]];
      d_->ctrl[a] = sim::ExplicitServoTorque(inertia, w, v, range, servo_, m_->opt.timestep);
    }
    d_->xfrc_applied[6 + 0] = force_x_;
    d_->xfrc_applied[6 + 1] = force_y_;
    mj_step(m_, d_);
    time_s_ += m_->opt.timestep;
    kinematics_stale_ = true;
  }

  double time_s() const override { return time_s_; }

  Eigen::Isometry3d TorsoPose() const override {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(d_->qpos[0], d_->qpos[1], d_->qpos[2]);
    t.linear() = Eigen::Quaterniond(d_->qpos[3], d_->qpos[4], d_->qpos[5], d_->qpos[6]).normalized().toRotationMatrix();
    return t;
  }

  gait::LegTargets JointAngles() const override {
    return sim::PerLegJoint(model_, [&](int b) { return d_->qpos[qpos_[static_cast<std::size_t>(b)]]; });
  }

  gait::LegTargets JointSpeeds() const override {
    return sim::PerLegJoint(model_, [&](int b) { return d_->qvel[dof_[static_cast<std::size_t>(b)]]; });
  }

  gait::LegTargets MotorTorques() const override {
    return sim::PerLegJoint(model_, [&](int b) { return d_->actuator_force[b - 1]; });
  }

  std::array<SoleState, 2> Soles() const override {
    Refresh();
    std::array<SoleState, 2> out{};
    int k = 0;
    for (const sim::Sole* s : {&model_.left_sole(), &model_.right_sole()}) {
      const Eigen::Isometry3d pose = WorldPose(mj_body_[static_cast<std::size_t>(s->body)]);
      const auto corners = s->Corners();
      for (std::size_t c = 0; c < corners.size(); ++c) out[static_cast<std::size_t>(k)].corners_m[c] = pose * corners[c];
      ++k;
    }
    return out;
  }

  // Each contact between a sole's geom and the world's, with its normal force (mj_contactForce's
  // first component, in the contact frame).
  std::array<std::vector<ContactPoint>, 2> SoleContacts() const override {
    std::array<std::vector<ContactPoint>, 2> out;
    const int feet[2] = {mj_body_[static_cast<std::size_t>(model_.left_sole().body)],
                         mj_body_[static_cast<std::size_t>(model_.right_sole().body)]};
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
      for (std::size_t k = 0; k < 2; ++k) {
        if (!((b1 == feet[k] && b2 == 0) || (b2 == feet[k] && b1 == 0))) continue;
        mjtNum f[6];
        mj_contactForce(m_, d_, i, f);
        if (f[0] > 0.0) out[k].push_back({Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]), f[0]});
      }
    }
    return out;
  }

  double TotalMassKg() const override { return mj_getTotalmass(m_); }

  void SetTorsoForce(double fx_n, double fy_n) override {
    force_x_ = fx_n;
    force_y_ = fy_n;
  }

  void SetBodyTargets(const std::vector<double>& targets_rad) override {
    const std::size_t n = std::min(targets_rad.size(), targets_.size());
    for (std::size_t b = 1; b < n; ++b) targets_[b] = sim::ClipToLimits(targets_rad[b], model_.limits()[b]);
  }

  std::vector<double> BodyJointAngles() const override {
    std::vector<double> out(targets_.size(), 0.0);
    for (std::size_t b = 1; b < out.size(); ++b) out[b] = d_->qpos[qpos_[b]];
    return out;
  }

  std::vector<double> BodyJointSpeeds() const override {
    std::vector<double> out(targets_.size(), 0.0);
    for (std::size_t b = 1; b < out.size(); ++b) out[b] = d_->qvel[dof_[b]];
    return out;
  }

  std::vector<double> BodyMotorTorques() const override {
    std::vector<double> out(targets_.size(), 0.0);
    for (std::size_t b = 1; b < out.size(); ++b) out[b] = d_->actuator_force[b - 1];
    return out;
  }

  std::vector<Eigen::Isometry3d> BodyPoses() const override {
    Refresh();
    std::vector<Eigen::Isometry3d> out(targets_.size(), Eigen::Isometry3d::Identity());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = WorldPose(mj_body_[i]);
    return out;
  }

  // Free joint: qvel[0..2] is the body origin's linear velocity in the world frame (the torso
  // body's frame is the tree's base frame, at whose origin MuJoCo puts the free joint),
  // qvel[3..5] the angular velocity in the body frame.
  Eigen::Vector3d TorsoLinearVelocity() const override {
    const Eigen::Vector3d v_origin(d_->qvel[0], d_->qvel[1], d_->qvel[2]);
    const Eigen::Matrix3d r = TorsoPose().linear();
    const Eigen::Vector3d w = TorsoAngularVelocity();
    const Eigen::Vector3d com_world = r * Eigen::Vector3d(m_->body_ipos[3], m_->body_ipos[4], m_->body_ipos[5]);
    return v_origin + w.cross(com_world);
  }

  Eigen::Vector3d TorsoAngularVelocity() const override {
    return TorsoPose().linear() * Eigen::Vector3d(d_->qvel[3], d_->qvel[4], d_->qvel[5]);
  }

  const mjModel* model() const { return m_; }

 private:
  // Body poses of the state after the last step (mj_step leaves those of the state before it).
  void Refresh() const {
    if (kinematics_stale_) {
      mj_kinematics(m_, d_);
      kinematics_stale_ = false;
    }
  }
  Eigen::Isometry3d WorldPose(int mj_body) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(d_->xpos[3 * mj_body], d_->xpos[3 * mj_body + 1], d_->xpos[3 * mj_body + 2]);
    pose.linear() = Eigen::Quaterniond(d_->xquat[4 * mj_body], d_->xquat[4 * mj_body + 1], d_->xquat[4 * mj_body + 2],
                                       d_->xquat[4 * mj_body + 3])
                        .normalized()
                        .toRotationMatrix();
    return pose;
  }

  const SimModel& model_;
  sim::ServoOptions servo_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<double> targets_;  // index = body
  std::vector<int> mj_body_, qpos_, dof_;  // index = body
  std::vector<sim::DcJointServo> dc_;      // index = body - 1: the nao-dc model's joints
  double force_x_ = 0.0, force_y_ = 0.0;
  double time_s_ = 0.0;
  mutable bool kinematics_stale_ = false;
};

}  // namespace

std::string MujocoModelXml(const SimModel& model, bool leg_collisions) {
  const auto& bodies = model.tree().bodies;
  std::vector<std::vector<int>> children(bodies.size());
  for (std::size_t i = 1; i < bodies.size(); ++i) children[static_cast<std::size_t>(bodies[i].parent)].push_back(static_cast<int>(i));
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"evogait-nao\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" boundinertia=\"0\"/>\n"
    << "<option timestep=\"0.002\" iterations=\"10\" integrator=\"implicit\"/>\n"
    << "<default><geom contype=\"0\" conaffinity=\"0\" condim=\"3\"/>"
    << "<joint armature=\"" << sim::ServoOptions{}.armature_kg_m2
    << "\" damping=\"0\" solreflimit=\"" << kLimitTimeConstS << " 1\"/></default>\n"
    << "<worldbody>\n"
    << "<geom name=\"floor\" type=\"plane\" size=\"50 50 0.1\" contype=\"1\" conaffinity=\"1\" "
       "condim=\"3\"/>\n";
  LegGeoms legs;
  WriteBody(model, 0, children, x, legs);
  x << "</worldbody>\n";
  if (leg_collisions) {
    x << "<contact>\n";
    for (const auto& l : legs.left)
      for (const auto& r : legs.right)
        x << "<pair geom1=\"" << l << "\" geom2=\"" << r << "\" condim=\"3\" solref=\"" << kLegContactTimeConstS
          << " 1\"/>\n";
    x << "</contact>\n";
  }
  x << "<actuator>\n";
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const double limit = model.limits()[i].effort_n_m;
    x << "<motor name=\"servo" << i << "\" joint=\"j" << i << "\" gear=\"1\""
      << " forcelimited=\"true\" forcerange=\"" << -limit << " " << limit << "\" ctrllimited=\"false\"/>\n";
  }
  x << "</actuator>\n</mujoco>\n";
  return x.str();
}

std::unique_ptr<sim::Engine> MakeMujocoWorld(const SimModel& model, const sim::PhysicsOptions& physics,
                                             const sim::ServoOptions& servo) {
  // A robust condition can switch a trial to MuJoCo after its options were validated.
  sim::RequireServoForEngine(sim::EngineKind::kMujoco, servo);
  return std::make_unique<MujocoWorld>(model, physics, servo);
}

std::vector<double> MujocoBodyMasses(const SimModel& model) {
  const auto compiled = Compiled(MujocoModelXml(model));
  std::vector<double> masses;
  for (std::size_t i = 0; i < model.tree().bodies.size(); ++i) {
    const std::string name = std::string("b").append(std::to_string(i));
    masses.push_back(compiled->body_mass[mj_name2id(compiled.get(), mjOBJ_BODY, name.c_str())]);
  }
  return masses;
}

}  // namespace evogait::mujoco
