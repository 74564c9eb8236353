#include "evogait/mujoco/mujoco_world.h"

#include <mujoco/mujoco.h>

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

// The velocity actuators' gain (N·m·s/rad). With the implicit integrator, h * kv is far above
// any leg joint's effective inertia, so a command is reached within a step unless the torque
// limit binds, as with Bullet's motor constraint.
constexpr double kVelocityGain = 200.0;

// Rotor inertia reflected through the gearbox (kg·m²) on every actuated joint. Without it,
// MuJoCo's stiff velocity servos on the light feet chatter against the soft contacts: the
// standing posture's feet slid at 5 cm/s and the torso crept 4.7 cm in 5 s; with 0.005, 0.01,
// 0.02 and 0.05 the creep was 8.8, 1.3, 0.0 and 0.0 mm (docs/crosscheck.md). 0.02 is the
// smallest value tried that stands still. Bullet's btMultiBody has no armature.
constexpr double kArmatureKgM2 = 0.02;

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

void WriteBody(const SimModel& m, int i, const std::vector<std::vector<int>>& children, std::ostringstream& x) {
  const auto& b = m.tree().bodies[static_cast<std::size_t>(i)];
  const Eigen::Isometry3d frame = i == 0 ? Eigen::Isometry3d::Identity() : b.joint_in_parent;
  x << "<body name=\"b" << i << "\" pos=\"" << Vec(frame.translation()) << "\" quat=\"" << Quat(frame.linear())
    << "\">\n";
  if (i == 0) {
    x << "<freejoint name=\"base\"/>\n";
  } else {
    x << "<joint name=\"j" << i << "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" << Vec(b.axis) << "\"/>\n";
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
  int k = 0;
  for (const sim::Sole* s : {&m.left_sole(), &m.right_sole()}) {
    if (s->body == i)
      x << "<geom name=\"sole" << k << "\" type=\"box\" size=\"" << Vec(s->box_size_m / 2.0) << "\" pos=\""
        << Vec(s->box_pose.translation()) << "\" quat=\"" << Quat(s->box_pose.linear())
        << "\" contype=\"0\" conaffinity=\"1\" condim=\"3\"/>\n";
    ++k;
  }
  for (int c : children[static_cast<std::size_t>(i)]) WriteBody(m, c, children, x);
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
    const auto compiled = Compiled(MujocoModelXml(model));
    m_ = mj_copyModel(nullptr, compiled.get());
    if (!m_) throw Error(ErrorCode::kInternal, "mujoco: cannot copy the model");
    m_->opt.timestep = physics.time_step_s;
    m_->opt.iterations = physics.solver_iterations;
    const double slope = physics.slope_deg * std::numbers::pi / 180.0;
    m_->opt.gravity[0] = -physics.gravity_mps2 * std::sin(slope);
    m_->opt.gravity[1] = 0.0;
    m_->opt.gravity[2] = -physics.gravity_mps2 * std::cos(slope);
    for (int g = 0; g < m_->ngeom; ++g) m_->geom_friction[3 * g] = physics.foot_friction;
    for (int v = 0; v < 6; ++v) m_->dof_armature[v] = 0.0;  // the armature is the motors', not the free base's
    const int bodies = static_cast<int>(model.tree().bodies.size());
    for (int i = 0; i < bodies; ++i) {
      const double s = static_cast<std::size_t>(i) < physics.body_mass_scale.size() ? physics.body_mass_scale[static_cast<std::size_t>(i)] : 1.0;
      m_->body_mass[i + 1] *= s;
      for (int k = 0; k < 3; ++k) m_->body_inertia[3 * (i + 1) + k] *= s;
    }
    for (int a = 0; a < m_->nu; ++a) {
      const double limit = sim::ServoTorqueLimit(model.limits()[static_cast<std::size_t>(a + 1)], servo.effort_scale);
      m_->actuator_forcerange[2 * a] = -limit;
      m_->actuator_forcerange[2 * a + 1] = limit;
    }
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
    std::vector<double> q(bodies.size(), 0.0);
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
      const int b = model_.body_of_leg_joint()[j];
      if (b > 0) q[static_cast<std::size_t>(b)] = sim::ClipToLimits(posture_rad[j], model_.limits()[static_cast<std::size_t>(b)]);
    }
    mj_resetData(m_, d_);
    d_->qpos[0] = 0.0;
    d_->qpos[1] = 0.0;
    d_->qpos[2] = sim::PlacementHeight(model_, q);
    d_->qpos[3] = 1.0;
    d_->qpos[4] = d_->qpos[5] = d_->qpos[6] = 0.0;
    for (std::size_t i = 1; i < bodies.size(); ++i) {
      d_->qpos[7 + i - 1] = q[i];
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
      d_->ctrl[a] = sim::ServoVelocityCommand(targets_[b], d_->qpos[7 + a], servo_.position_gain_per_s, model_.limits()[b]);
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
    gait::LegTargets q{};
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
      const int b = model_.body_of_leg_joint()[j];
      q[j] = b > 0 ? d_->qpos[7 + b - 1] : 0.0;
    }
    return q;
  }

  std::array<SoleState, 2> Soles() const override {
    if (kinematics_stale_) {
      mj_kinematics(m_, d_);  // poses of the state after the last step
      kinematics_stale_ = false;
    }
    std::array<SoleState, 2> out{};
    int k = 0;
    for (const sim::Sole* s : {&model_.left_sole(), &model_.right_sole()}) {
      const int body = s->body + 1;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(d_->xpos[3 * body], d_->xpos[3 * body + 1], d_->xpos[3 * body + 2]);
      pose.linear() = Eigen::Quaterniond(d_->xquat[4 * body], d_->xquat[4 * body + 1], d_->xquat[4 * body + 2],
                                         d_->xquat[4 * body + 3])
                          .normalized()
                          .toRotationMatrix();
      const auto corners = s->Corners();
      for (std::size_t c = 0; c < corners.size(); ++c) out[static_cast<std::size_t>(k)].corners_m[c] = pose * corners[c];
      ++k;
    }
    return out;
  }

  void SetTorsoForce(double fx_n, double fy_n) override {
    force_x_ = fx_n;
    force_y_ = fy_n;
  }

  const mjModel* model() const { return m_; }

 private:
  const SimModel& model_;
  sim::ServoOptions servo_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<double> targets_;  // index = body
  double force_x_ = 0.0, force_y_ = 0.0;
  double time_s_ = 0.0;
  mutable bool kinematics_stale_ = false;
};

}  // namespace

std::string MujocoModelXml(const SimModel& model) {
  const auto& bodies = model.tree().bodies;
  std::vector<std::vector<int>> children(bodies.size());
  for (std::size_t i = 1; i < bodies.size(); ++i) children[static_cast<std::size_t>(bodies[i].parent)].push_back(static_cast<int>(i));
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"evogait-nao\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" boundinertia=\"0\"/>\n"
    << "<option timestep=\"0.002\" iterations=\"10\" integrator=\"implicit\"/>\n"
    << "<default><geom contype=\"0\" conaffinity=\"0\" condim=\"3\"/>"
    << "<joint armature=\"" << kArmatureKgM2 << "\" damping=\"0\" limited=\"false\"/></default>\n"
    << "<worldbody>\n"
    << "<geom name=\"floor\" type=\"plane\" size=\"50 50 0.1\" contype=\"1\" conaffinity=\"1\" condim=\"3\"/>\n";
  WriteBody(model, 0, children, x);
  x << "</worldbody>\n<actuator>\n";
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const double limit = model.limits()[i].effort_n_m;
    x << "<velocity name=\"servo" << i << "\" joint=\"j" << i << "\" kv=\"" << kVelocityGain
      << "\" forcelimited=\"true\" forcerange=\"" << -limit << " " << limit << "\" ctrllimited=\"false\"/>\n";
  }
  x << "</actuator>\n</mujoco>\n";
  return x.str();
}

std::unique_ptr<sim::Engine> MakeMujocoWorld(const SimModel& model, const sim::PhysicsOptions& physics,
                                             const sim::ServoOptions& servo) {
  return std::make_unique<MujocoWorld>(model, physics, servo);
}

std::vector<double> MujocoBodyMasses(const SimModel& model) {
  const auto compiled = Compiled(MujocoModelXml(model));
  std::vector<double> masses;
  for (std::size_t i = 0; i < model.tree().bodies.size(); ++i) masses.push_back(compiled->body_mass[i + 1]);
  return masses;
}

}  // namespace evogait::mujoco
