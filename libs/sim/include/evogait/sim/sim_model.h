// The simulated Nao: the URDF robot reduced to what a walking trial moves. Immutable and shared
// (std::shared_ptr<const SimModel>) by every trial on every thread.
//
// The ten leg joints the CPG drives (hip roll, hip pitch, knee, ankle pitch, ankle roll per leg)
// are actuated. Everything the trial holds still is welded with exact mass properties: the hip
// yaw-pitch motor at 0 (the paper holds hip yaw at 0), the head straight, and the arms hanging
// by the sides (see kHeldArmPosture). The base body is the torso with head, arms and pelvises.
//
// The whole-body scope (Scope::kWholeBody, for the live robot) actuates every revolute joint of
// the URDF: head, arms, both hip yaw-pitch joints and the legs. Its held posture is the targets'
// starting point rather than a weld.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "evogait/gait/cpg.h"
#include "evogait/robot/body_tree.h"
#include "evogait/robot/robot_model.h"

namespace evogait::sim {

struct ActuatorLimits {
  double lower_rad, upper_rad;
  double velocity_rad_per_s;  // URDF velocity limit: the servo never commands more
  double effort_n_m;          // URDF effort: the continuous torque limit
  // The joint's motor through an ideal gearbox (robot/nao_motors.h): torque at rest and speed
  // at which the available torque falls to zero.
  double stall_torque_n_m;
  double no_load_speed_rad_per_s;
  double reflected_inertia_kg_m2;  // the rotor's inertia through the gearbox, N² J
};

struct Sole {
  int body = -1;                                            // foot body
  Eigen::Isometry3d box_pose = Eigen::Isometry3d::Identity();  // sole box in the foot body frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();
  // The four bottom corners of the sole in the foot body frame.
  std::array<Eigen::Vector3d, 4> Corners() const;
};

// Which leg a body belongs to: the bodies from the hip roll joint down.
enum class LegSide { kNone, kLeft, kRight };

// Which joints are actuated: the ten CPG leg joints (trials), or every revolute joint.
enum class Scope { kLegs, kWholeBody };

class SimModel {
 public:
  // Builds from URDF text of a Nao H25 (throws Error on malformed input or missing joints).
  static std::shared_ptr<const SimModel> FromUrdf(std::string_view urdf_xml, Scope scope = Scope::kLegs);
  // Reads and builds models/nao/nao_h25_v5.urdf or `path`.
  static std::shared_ptr<const SimModel> LoadFile(const std::string& path, Scope scope = Scope::kLegs);
  static std::string DefaultUrdfPath();

  const robot::RobotModel& robot() const { return robot_; }
  const robot::BodyTree& tree() const { return tree_; }
  const std::map<std::string, double>& held_angles_rad() const { return held_; }
  // Body index driven by each LegJoint, -1 for the held hip yaw-pitch joints.
  const std::array<int, gait::kLegJointCount>& body_of_leg_joint() const { return leg_body_; }
  // Limits of the joint into each body (index = body; unused for the base).
  const std::vector<ActuatorLimits>& limits() const { return limits_; }
  // Leg of each body (index = body).
  const std::vector<LegSide>& leg_side() const { return leg_side_; }
  // Total mass of the simulated bodies (kg).
  double total_mass_kg() const { return total_mass_kg_; }
  Scope scope() const { return scope_; }
  // URDF name of the joint into each body ("" for the base).
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // Body driven by the joint `name`, -1 if the joint is not actuated in this scope.
  int BodyOfJoint(std::string_view name) const;
  // One angle per body (the base's 0): the legs in `legs` (LegJoint order), every other joint
  // at its held angle, all clipped to the joint limits. Where engines place the robot.
  std::vector<double> Posture(const gait::LegTargets& legs) const;
  const Sole& left_sole() const { return left_sole_; }
  const Sole& right_sole() const { return right_sole_; }

 private:
  Scope scope_ = Scope::kLegs;
  std::vector<std::string> joint_names_;
  robot::RobotModel robot_;
  robot::BodyTree tree_;
  std::map<std::string, double> held_;
  std::array<int, gait::kLegJointCount> leg_body_{};
  std::vector<ActuatorLimits> limits_;
  std::vector<LegSide> leg_side_;
  double total_mass_kg_ = 0.0;
  Sole left_sole_, right_sole_;
};

// Arms down by the sides, elbows slightly bent (rad).
const std::map<std::string, double>& HeldArmPosture();

}  // namespace evogait::sim
