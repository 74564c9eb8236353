// One trial's mutable physics state, behind one interface that every physics engine implements
// (libs/engines: bullet_world.h, mujoco_world.h; made by engines::MakeEngine). The trial timeline, the servo law and the
// indicators are engine-neutral (trial_loop.h, servo.h, indicators.h); an engine only places
// the robot, holds the servo targets, steps, and reports the torso, the joints and the soles.
//
// A step is: actuate (the servo law of servo.h, from the held targets) -> physics (one step of
// exactly time_step_s). Targets are set by the caller at the control rate.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "evogait/gait/cpg.h"
#include "evogait/sim/indicators.h"
#include "evogait/sim/options.h"
#include "evogait/sim/sim_model.h"

namespace evogait::sim {

class Engine {
 public:
  virtual ~Engine() = default;
  // Puts the robot at rest in the given leg posture, torso upright at the origin facing +x,
  // with the lowest sole corner touching the ground (PlacementHeight). Sets the targets to it.
  virtual void Place(const gait::LegTargets& posture_rad) = 0;
  // Holds these targets (clipped to the joint limits) until the next call.
  virtual void SetTargets(const gait::LegTargets& targets_rad) = 0;
  virtual void Step() = 0;
  virtual double time_s() const = 0;
  // World pose of the torso link frame.
  virtual Eigen::Isometry3d TorsoPose() const = 0;
  // Actuated joint angles, speeds and the torques their motors gave in the last step, indexed
  // by LegJoint (held joints report 0). Hard-stop torques are not motor torques.
  virtual gait::LegTargets JointAngles() const = 0;
  virtual gait::LegTargets JointSpeeds() const = 0;
  virtual gait::LegTargets MotorTorques() const = 0;
  // The four bottom corners of each sole in the world: left, right.
  struct SoleState {
    std::array<Eigen::Vector3d, 4> corners_m;
  };
  virtual std::array<SoleState, 2> Soles() const = 0;
  // The ground's contacts on each sole (left, right) in the last step: world points and the
  // normal force at each (N).
  struct ContactPoint {
    Eigen::Vector3d point_m;
    double normal_force_n;
  };
  virtual std::array<std::vector<ContactPoint>, 2> SoleContacts() const = 0;
  // Mass of the simulated robot (kg), with the options' mass scales.
  virtual double TotalMassKg() const = 0;
  // A horizontal force (N, world frame) on the torso during the following steps until changed.
  virtual void SetTorsoForce(double fx_n, double fy_n) = 0;

  // Whole-body access (the live robot), one entry per body of the model's tree, the base's
  // entry unused: targets of the joint into each body (clipped to its limits, held until the
  // next call), its angle, speed and last motor torque, and every body frame's world pose.
  virtual void SetBodyTargets(const std::vector<double>& targets_rad) = 0;
  virtual std::vector<double> BodyJointAngles() const = 0;
  virtual std::vector<double> BodyJointSpeeds() const = 0;
  virtual std::vector<double> BodyMotorTorques() const = 0;
  virtual std::vector<Eigen::Isometry3d> BodyPoses() const = 0;
  // World-frame velocity of the torso's centre of mass (m/s) and its angular velocity (rad/s).
  virtual Eigen::Vector3d TorsoLinearVelocity() const = 0;
  virtual Eigen::Vector3d TorsoAngularVelocity() const = 0;

  // The torso sample for the indicators: ground position, height and tilt.
  TorsoSample Torso(double gait_time_s) const;
  // Lowest sole corner height of both feet (m).
  double LowestSoleCornerZ() const;
};

// Per LegJoint, `of(body)` for the body the joint drives, and 0 for the held hip yaw-pitch
// joints: how an engine reports its joints' angles, speeds and torques.
template <class F>
gait::LegTargets PerLegJoint(const SimModel& model, F of) {
  gait::LegTargets out{};
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
    const int b = model.body_of_leg_joint()[j];
    out[j] = b > 0 ? of(b) : 0.0;
  }
  return out;
}

// The world's gravity vector (m/s^2): a slope of angle a (uphill along +x) is the flat ground
// with gravity tilted by a about y. Every engine and every sensor model uses this one.
Eigen::Vector3d GravityVector(const PhysicsOptions& physics);

// Height of the torso frame that puts the lowest sole corner on the ground, for the torso
// upright at the origin and these joint angles (one per body; the base's entry is ignored).
double PlacementHeight(const SimModel& model, const std::vector<double>& joint_angles_rad);

}  // namespace evogait::sim
