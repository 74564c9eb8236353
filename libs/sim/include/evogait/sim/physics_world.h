// One trial's mutable physics state: a Bullet btMultiBody Nao standing on a flat ground, with
// one motor per actuated joint. Created per trial, stepped, thrown away; it only reads the
// shared SimModel. Bullet stays behind this interface.
//
// A step is: actuate (servo velocity commands from the held targets) -> physics (one Bullet
// step of exactly time_step_s). Targets are set by the caller at the control rate.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "evogait/gait/cpg.h"
#include "evogait/sim/indicators.h"
#include "evogait/sim/options.h"
#include "evogait/sim/sim_model.h"

namespace evogait::sim {

class PhysicsWorld {
 public:
  PhysicsWorld(const SimModel& model, const PhysicsOptions& physics, const ServoOptions& servo);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Puts the robot at rest in the given leg posture, torso upright at the origin facing +x,
  // with the lowest sole corner touching the ground. Also sets the servo targets to it.
  void Place(const gait::LegTargets& posture_rad);
  // Holds these targets (clipped to the joint limits) until the next call.
  void SetTargets(const gait::LegTargets& targets_rad);
  void Step();

  double time_s() const { return time_s_; }
  // World pose of the torso link frame.
  Eigen::Isometry3d TorsoPose() const;
  TorsoSample Torso(double gait_time_s) const;
  // Actuated joint angles, indexed by LegJoint (held joints report their held angle).
  gait::LegTargets JointAngles() const;
  // Lowest sole corner height of both feet (m).
  double LowestSoleCornerZ() const;
  // The four bottom corners of each sole in the world: left, right.
  struct SoleState {
    std::array<Eigen::Vector3d, 4> corners_m;
  };
  std::array<SoleState, 2> Soles() const;
  // A horizontal force (N, world frame) on the torso during the following steps until changed.
  void SetTorsoForce(double fx_n, double fy_n);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double time_s_ = 0.0;
};

// Clips a target into the joint's limits.
double ClipToLimits(double target_rad, const ActuatorLimits& limits);
// The servo's velocity command: gain * (target - angle), capped at the velocity limit.
double ServoVelocityCommand(double target_rad, double angle_rad, double gain_per_s,
                            const ActuatorLimits& limits);

}  // namespace evogait::sim
