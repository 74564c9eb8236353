#include "evogait/sim/sim_model.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "evogait/common/error.h"
#include "evogait/robot/nao_motors.h"

namespace evogait::sim {

const std::map<std::string, double>& HeldArmPosture() {
  static const std::map<std::string, double> posture = {
      {"LShoulderPitch", 1.45}, {"RShoulderPitch", 1.45}, {"LShoulderRoll", 0.15},
      {"RShoulderRoll", -0.15}, {"LElbowYaw", -1.2},      {"RElbowYaw", 1.2},
      {"LElbowRoll", -0.5},     {"RElbowRoll", 0.5},      {"LWristYaw", 0.0},
      {"RWristYaw", 0.0},       {"HeadYaw", 0.0},         {"HeadPitch", 0.0},
      {"LHipYawPitch", 0.0},    {"RHipYawPitch", 0.0},
  };
  return posture;
}

std::array<Eigen::Vector3d, 4> Sole::Corners() const {
  const Eigen::Vector3d h = box_size_m / 2.0;
  return {box_pose * Eigen::Vector3d(h.x(), h.y(), -h.z()),
          box_pose * Eigen::Vector3d(h.x(), -h.y(), -h.z()),
          box_pose * Eigen::Vector3d(-h.x(), h.y(), -h.z()),
          box_pose * Eigen::Vector3d(-h.x(), -h.y(), -h.z())};
}

std::shared_ptr<const SimModel> SimModel::FromUrdf(std::string_view urdf_xml, Scope scope) {
  auto m = std::make_shared<SimModel>();
  m->scope_ = scope;
  m->robot_ = robot::RobotModel::FromUrdf(urdf_xml);
  m->held_ = HeldArmPosture();
  std::vector<std::string> actuated;
  if (scope == Scope::kWholeBody) {
    for (const auto& j : m->robot_.joints())
      if (j.type == robot::JointType::kRevolute) actuated.push_back(j.name);
  } else {
    for (std::size_t i = 0; i < gait::kLegJointCount; ++i) {
      const auto j = static_cast<gait::LegJoint>(i);
      if (j == gait::LegJoint::kLHipYawPitch || j == gait::LegJoint::kRHipYawPitch) continue;
      actuated.emplace_back(gait::LegJointName(j));
    }
  }
  m->tree_ = robot::Reduce(m->robot_, actuated, m->held_);
  m->limits_.assign(m->tree_.bodies.size(), ActuatorLimits{0, 0, 0, 0, 0, 0, 0});
  m->joint_names_.assign(m->tree_.bodies.size(), "");
  for (std::size_t b = 1; b < m->tree_.bodies.size(); ++b) {
    const auto& j = m->robot_.joints()[static_cast<std::size_t>(m->tree_.bodies[b].joint)];
    m->joint_names_[b] = j.name;
    const auto drive = robot::NaoJointDrive(j.name);
    if (!drive) ThrowInvalid("urdf: joint " + j.name + " has no known motor (robot/nao_motors.h)");
    m->limits_[b] = {j.lower_rad, j.upper_rad, j.velocity_limit_rad_per_s, j.effort_limit_n_m,
                     drive->StallTorqueNm(), drive->NoLoadSpeedRadPerS(), drive->ReflectedInertiaKgM2()};
  }
  for (std::size_t i = 0; i < gait::kLegJointCount; ++i) {
    m->leg_body_[i] = -1;
    const auto j = static_cast<gait::LegJoint>(i);
    const bool yaw = j == gait::LegJoint::kLHipYawPitch || j == gait::LegJoint::kRHipYawPitch;
    if (yaw && scope == Scope::kLegs) continue;
    const auto& joint = m->robot_.JointNamed(gait::LegJointName(j));
    const auto& child = m->robot_.links()[static_cast<std::size_t>(joint.child_link)].name;
    m->leg_body_[i] = m->tree_.FindBody(child);
  }
  const int left_hip = m->leg_body_[gait::Index(gait::LegJoint::kLHipRoll)];
  const int right_hip = m->leg_body_[gait::Index(gait::LegJoint::kRHipRoll)];
  m->leg_side_.assign(m->tree_.bodies.size(), LegSide::kNone);
  for (std::size_t b = 0; b < m->tree_.bodies.size(); ++b) {
    m->total_mass_kg_ += m->tree_.bodies[b].inertial.mass_kg;
    for (int i = static_cast<int>(b); i > 0; i = m->tree_.bodies[static_cast<std::size_t>(i)].parent) {
      if (i == left_hip) m->leg_side_[b] = LegSide::kLeft;
      if (i == right_hip) m->leg_side_[b] = LegSide::kRight;
    }
  }
  auto sole = [&](const std::string& foot_link) {
    Sole s;
    s.body = m->tree_.BodyOfLink(foot_link);
    if (s.body < 0) ThrowInvalid("urdf: no foot link " + foot_link);
    const auto& body = m->tree_.bodies[static_cast<std::size_t>(s.body)];
    for (std::size_t k = 0; k < body.collisions.size(); ++k) {
      if (body.collision_links[k] == foot_link && body.collisions[k].type == robot::ShapeType::kBox) {
        s.box_pose = body.collisions[k].pose;
        s.box_size_m = body.collisions[k].box_size_m;
        return s;
      }
    }
    ThrowInvalid("urdf: foot link " + foot_link + " needs a box collision for its sole");
  };
  m->left_sole_ = sole("l_ankle");
  m->right_sole_ = sole("r_ankle");
  return m;
}

int SimModel::BodyOfJoint(std::string_view name) const {
  for (std::size_t b = 1; b < joint_names_.size(); ++b)
    if (joint_names_[b] == name) return static_cast<int>(b);
  return -1;
}

std::vector<double> SimModel::Posture(const gait::LegTargets& legs) const {
  std::vector<double> q(tree_.bodies.size(), 0.0);
  for (std::size_t b = 1; b < q.size(); ++b) {
    const auto it = held_.find(joint_names_[b]);
    if (it != held_.end()) q[b] = it->second;
  }
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
    const int b = leg_body_[j];
    if (b > 0) q[static_cast<std::size_t>(b)] = legs[j];
  }
  for (std::size_t b = 1; b < q.size(); ++b) q[b] = std::clamp(q[b], limits_[b].lower_rad, limits_[b].upper_rad);
  return q;
}

std::string SimModel::DefaultUrdfPath() { return robot::DefaultUrdfPath(); }

std::shared_ptr<const SimModel> SimModel::LoadFile(const std::string& path, Scope scope) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::kNotFound, "robot model " + path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return FromUrdf(ss.str(), scope);
}

}  // namespace evogait::sim
