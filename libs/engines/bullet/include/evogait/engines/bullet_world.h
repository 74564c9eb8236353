// The Bullet engine (sim/engine.h): a btMultiBody Nao standing on a flat ground, with a rotor
// inertia (armature) on each actuated joint, a servo per joint that realises the servo law
// (servo.h) as an explicit torque (ServoMode::kExplicit, the default, as the MuJoCo engine does)
// or as a velocity constraint row solved with the contacts (kConstraint), a hard stop at each
// joint's limits, and the two legs colliding with each other. Created per trial, stepped, thrown
// away; it only reads the shared SimModel. Bullet stays behind this interface.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "evogait/gait/cpg.h"
#include "evogait/sim/engine.h"
#include "evogait/sim/indicators.h"
#include "evogait/sim/servo.h"
#include "evogait/sim/options.h"
#include "evogait/sim/sim_model.h"

namespace evogait::bullet {

class BulletWorld : public sim::Engine {
 public:
  BulletWorld(const sim::SimModel& model, const sim::PhysicsOptions& physics, const sim::ServoOptions& servo);
  ~BulletWorld() override;
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  void Place(const gait::LegTargets& posture_rad) override;
  void SetTargets(const gait::LegTargets& targets_rad) override;
  void Step() override;
  double time_s() const override { return time_s_; }
  Eigen::Isometry3d TorsoPose() const override;
  gait::LegTargets JointAngles() const override;
  gait::LegTargets JointSpeeds() const override;
  gait::LegTargets MotorTorques() const override;
  std::array<sim::Engine::SoleState, 2> Soles() const override;
  std::array<std::vector<sim::Engine::ContactPoint>, 2> SoleContacts() const override;
  double TotalMassKg() const override;
  void SetTorsoForce(double fx_n, double fy_n) override;
  void SetBodyTargets(const std::vector<double>& targets_rad) override;
  std::vector<double> BodyJointAngles() const override;
  std::vector<double> BodyJointSpeeds() const override;
  std::vector<double> BodyMotorTorques() const override;
  std::vector<Eigen::Isometry3d> BodyPoses() const override;
  Eigen::Vector3d TorsoLinearVelocity() const override;
  Eigen::Vector3d TorsoAngularVelocity() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double time_s_ = 0.0;
};


}  // namespace evogait::bullet
