#include "evogait/robot/body_tree.h"

#include <algorithm>
#include <set>

#include "evogait/common/error.h"

namespace evogait::robot {
namespace {

double HeldAngle(const std::map<std::string, double>& held, const Joint& j) {
  if (j.type != JointType::kRevolute) return 0.0;
  auto it = held.find(j.name);
  return it == held.end() ? 0.0 : it->second;
}

}  // namespace

double BodyTree::TotalMassKg() const {
  double m = 0.0;
  for (const auto& b : bodies) m += b.inertial.mass_kg;
  return m;
}

int BodyTree::FindBody(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

int BodyTree::BodyOfLink(const std::string& link) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto& m = bodies[i].merged_links;
    if (std::find(m.begin(), m.end(), link) != m.end()) return static_cast<int>(i);
  }
  return -1;
}

BodyTree Reduce(const RobotModel& model, const std::vector<std::string>& actuated,
                const std::map<std::string, double>& held_angles_rad) {
  std::set<std::string> active;
  for (const auto& name : actuated) {
    auto j = model.FindJoint(name);
    if (!j) ThrowInvalid("actuated joint " + name + ": no such joint in " + model.name());
    if (model.joints()[static_cast<std::size_t>(*j)].type != JointType::kRevolute)
      ThrowInvalid("actuated joint " + name + ": not a revolute joint");
    active.insert(name);
  }
  for (const auto& [name, angle] : held_angles_rad) {
    (void)angle;
    if (!model.FindJoint(name)) ThrowInvalid("held joint " + name + ": no such joint");
  }

  BodyTree tree;
  // Work list of (link, body it belongs to, pose of the link frame in that body's frame).
  struct Item {
    int link;
    int body;
    Eigen::Isometry3d link_in_body;
  };
  std::vector<Item> stack;
  Body base;
  base.name = model.links()[static_cast<std::size_t>(model.root_link())].name;
  tree.bodies.push_back(base);
  stack.push_back({model.root_link(), 0, Eigen::Isometry3d::Identity()});
  while (!stack.empty()) {
    Item item = stack.back();
    stack.pop_back();
    const Link& link = model.links()[static_cast<std::size_t>(item.link)];
    Body& body = tree.bodies[static_cast<std::size_t>(item.body)];
    body.merged_links.push_back(link.name);
    body.inertial = Combine(body.inertial, Transform(link.inertial, item.link_in_body));
    for (const auto& c : link.collisions) {
      CollisionShape s = c;
      s.pose = item.link_in_body * c.pose;
      body.collisions.push_back(s);
      body.collision_links.push_back(link.name);
    }
    const std::vector<int>& children = link.child_joints;
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      const Joint& j = model.joints()[static_cast<std::size_t>(*it)];
      if (active.count(j.name)) {
        Body child;
        child.name = model.links()[static_cast<std::size_t>(j.child_link)].name;
        child.parent = item.body;
        child.joint = *it;
        child.joint_in_parent = item.link_in_body * j.origin;
        child.axis = j.axis;
        const int index = static_cast<int>(tree.bodies.size());
        tree.bodies.push_back(child);
        stack.push_back({j.child_link, index, Eigen::Isometry3d::Identity()});
      } else {
        stack.push_back(
            {j.child_link, item.body, item.link_in_body * j.origin * JointMotion(j, HeldAngle(held_angles_rad, j))});
      }
    }
  }
  return tree;
}

std::vector<Eigen::Isometry3d> ForwardKinematics(const BodyTree& tree,
                                                 const Eigen::Isometry3d& base_pose,
                                                 const std::vector<double>& joint_angles_rad) {
  std::vector<Eigen::Isometry3d> poses(tree.bodies.size(), base_pose);
  for (std::size_t i = 1; i < tree.bodies.size(); ++i) {
    const Body& b = tree.bodies[i];
    const double q = i < joint_angles_rad.size() ? joint_angles_rad[i] : 0.0;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.linear() = Eigen::AngleAxisd(q, b.axis).toRotationMatrix();
    poses[i] = poses[static_cast<std::size_t>(b.parent)] * b.joint_in_parent * motion;
  }
  return poses;
}

Eigen::Isometry3d LinkInBody(const RobotModel& model, const BodyTree& tree,
                             const std::map<std::string, double>& held_angles_rad,
                             const std::string& link) {
  const int body = tree.BodyOfLink(link);
  if (body < 0) throw Error(ErrorCode::kNotFound, "link " + link + " is not in the body tree");
  const std::string& root = tree.bodies[static_cast<std::size_t>(body)].name;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  auto li = model.FindLink(link);
  while (model.links()[static_cast<std::size_t>(*li)].name != root) {
    const Joint& j =
        model.joints()[static_cast<std::size_t>(model.links()[static_cast<std::size_t>(*li)].parent_joint)];
    t = j.origin * JointMotion(j, HeldAngle(held_angles_rad, j)) * t;
    li = j.parent_link;
  }
  return t;
}

}  // namespace evogait::robot
