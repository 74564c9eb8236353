// The transport delay of a joint command (servo.transport_delay_s): from the 100 Hz command to
// the servo acting on it, as the Nao's DCM cycle and motor board delay it. An engine decorator,
// so that one implementation serves both engines and the live robot: engines::MakeEngine wraps
// the engine in it when the delay is not 0. Targets given at simulated time t reach the wrapped
// engine at the first physics step at or after t + delay; until then it holds the ones before
// (after Place: the placed posture). Everything else passes through.
#pragma once

#include <deque>
#include <memory>
#include <variant>
#include <vector>

#include "evogait/sim/engine.h"

namespace evogait::sim {

class DelayedEngine : public Engine {
 public:
  // delay_s > 0; dt_s: the physics step (the wrapped engine's clock advances by it).
  DelayedEngine(std::unique_ptr<Engine> inner, double delay_s, double dt_s);

  void Place(const gait::LegTargets& posture_rad) override;
  void SetTargets(const gait::LegTargets& targets_rad) override;
  void Step() override;
  double time_s() const override { return inner_->time_s(); }
  Eigen::Isometry3d TorsoPose() const override { return inner_->TorsoPose(); }
  gait::LegTargets JointAngles() const override { return inner_->JointAngles(); }
  gait::LegTargets JointSpeeds() const override { return inner_->JointSpeeds(); }
  gait::LegTargets MotorTorques() const override { return inner_->MotorTorques(); }
  std::array<SoleState, 2> Soles() const override { return inner_->Soles(); }
  std::array<std::vector<ContactPoint>, 2> SoleContacts() const override { return inner_->SoleContacts(); }
  double TotalMassKg() const override { return inner_->TotalMassKg(); }
  void SetTorsoForce(double fx_n, double fy_n) override { inner_->SetTorsoForce(fx_n, fy_n); }
  void SetBodyTargets(const std::vector<double>& targets_rad) override;
  std::vector<double> BodyJointAngles() const override { return inner_->BodyJointAngles(); }
  std::vector<double> BodyJointSpeeds() const override { return inner_->BodyJointSpeeds(); }
  std::vector<double> BodyMotorTorques() const override { return inner_->BodyMotorTorques(); }
  std::vector<Eigen::Isometry3d> BodyPoses() const override { return inner_->BodyPoses(); }
  Eigen::Vector3d TorsoLinearVelocity() const override { return inner_->TorsoLinearVelocity(); }
  Eigen::Vector3d TorsoAngularVelocity() const override { return inner_->TorsoAngularVelocity(); }

 private:
  struct Pending {
    double due_s;
    std::variant<gait::LegTargets, std::vector<double>> targets;
  };
  std::unique_ptr<Engine> inner_;
  double delay_s_;
  double dt_s_;
  std::deque<Pending> pending_;  // in the order given, so in due order
};

}  // namespace evogait::sim
