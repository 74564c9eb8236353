// A reduced rigid-body tree for simulation: the URDF tree with every joint that a trial holds
// still welded at a chosen angle and its child links merged into the parent body, with mass,
// centre of mass and inertia combined exactly (parallel-axis theorem) and collision shapes
// carried over. The full RobotModel stays untouched for other uses.
//
// A body's frame is the URDF frame of its first (root-most) link. Body 0 is the floating base.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "evogait/robot/robot_model.h"

namespace evogait::robot {

struct Body {
  std::string name;               // name of the body's root-most URDF link
  std::vector<std::string> merged_links;  // every URDF link welded into it, its own first
  int parent = -1;                // parent body, -1 for the base
  // Actuated joint between the parent body and this body (unused for the base).
  int joint = -1;                                    // index into RobotModel::joints()
  Eigen::Isometry3d joint_in_parent = Eigen::Isometry3d::Identity();  // joint frame, parent body frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // in this body's frame
  Inertial inertial;                                 // in this body's frame
  std::vector<CollisionShape> collisions;            // in this body's frame
  std::vector<std::string> collision_links;          // URDF link of each collision shape
};

struct BodyTree {
  std::vector<Body> bodies;  // parents precede children
  double TotalMassKg() const;
  int FindBody(const std::string& name) const;  // -1 if absent
  // The body holding URDF link `link` (merged or not); -1 if absent.
  int BodyOfLink(const std::string& link) const;
};

// Keeps the revolute joints named in `actuated` as joints and welds every other joint: fixed
// joints at their origin, other revolute joints at `held_angles_rad[name]` (0 if absent).
// Throws Error(kInvalidArgument) for an unknown joint name.
BodyTree Reduce(const RobotModel& model, const std::vector<std::string>& actuated,
                const std::map<std::string, double>& held_angles_rad);

// World pose of every body's frame for a base pose and joint angles (one per body; the base's
// entry is ignored).
std::vector<Eigen::Isometry3d> ForwardKinematics(const BodyTree& tree,
                                                 const Eigen::Isometry3d& base_pose,
                                                 const std::vector<double>& joint_angles_rad);

// Pose of URDF link `link` relative to its body's frame when merged into a body (identity for a
// body's own root link). Throws Error(kNotFound) if the link is not in the tree.
Eigen::Isometry3d LinkInBody(const RobotModel& model, const BodyTree& tree,
                             const std::map<std::string, double>& held_angles_rad,
                             const std::string& link);

}  // namespace evogait::robot
