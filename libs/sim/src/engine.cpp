#include "evogait/sim/engine.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "evogait/sim/sim_model.h"

namespace evogait::sim {

Eigen::Vector3d GravityVector(const PhysicsOptions& physics) {
  const double slope = physics.slope_deg * std::numbers::pi / 180.0;
  return {-physics.gravity_mps2 * std::sin(slope), 0.0, -physics.gravity_mps2 * std::cos(slope)};
}

TorsoSample Engine::Torso(double gait_time_s) const {
  const Eigen::Isometry3d t = TorsoPose();
  // Angle between the torso's z axis and the vertical; atan2 stays accurate near zero, where
  // acos of a float-rounded cosine would not.
  const Eigen::Vector3d z = t.linear().col(2);
  const double tilt = std::atan2(std::hypot(z.x(), z.y()), z.z());
  return {gait_time_s, t.translation().x(), t.translation().y(), t.translation().z(), tilt};
}

double Engine::LowestSoleCornerZ() const {
  double lowest = 1e9;
  for (const auto& sole : Soles())
    for (const auto& c : sole.corners_m) lowest = std::min(lowest, c.z());
  return lowest;
}

double PlacementHeight(const SimModel& model, const std::vector<double>& joint_angles_rad) {
  // Forward kinematics with the torso at the origin, then lift so the lowest sole corner is on
  // the ground (computed from the corners, not from bounding boxes).
  const auto poses = robot::ForwardKinematics(model.tree(), Eigen::Isometry3d::Identity(), joint_angles_rad);
  double lowest = 1e9;
  for (const Sole* s : {&model.left_sole(), &model.right_sole()})
    for (const auto& c : s->Corners()) lowest = std::min(lowest, (poses[static_cast<std::size_t>(s->body)] * c).z());
  return -lowest;
}

}  // namespace evogait::sim
