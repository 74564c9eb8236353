#include "evogait/sim/servo.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "evogait/gait/cpg.h"

namespace evogait::sim {

double ClipToLimits(double target_rad, const ActuatorLimits& limits) {
  return std::clamp(target_rad, limits.lower_rad, limits.upper_rad);
}

double ServoVelocityCommand(double target_rad, double angle_rad, double gain_per_s, const ActuatorLimits& limits) {
  const double v = gain_per_s * (target_rad - angle_rad);
  return std::clamp(v, -limits.velocity_rad_per_s, limits.velocity_rad_per_s);
}

TorqueRange ServoTorqueRange(const ActuatorLimits& limits, const ServoOptions& servo, double w) {
  const double continuous = limits.effort_n_m * servo.effort_scale;
  if (!TorqueSpeedLimit(servo.model) || limits.no_load_speed_rad_per_s <= 0.0) return {-continuous, continuous};
  const double stall = limits.stall_torque_n_m * servo.gearbox_efficiency * servo.effort_scale;
  const double r = w / limits.no_load_speed_rad_per_s;
  TorqueRange t{std::max(-continuous, stall * (-1.0 - r)), std::min(continuous, stall * (1.0 - r))};
  if (t.upper_n_m < t.lower_n_m) {  // driven past the no-load speed: only braking is left
    if (w > 0.0) t.lower_n_m = t.upper_n_m;
    else t.upper_n_m = t.lower_n_m;
  }
  return t;
}

double ServoTorqueBound(const ActuatorLimits& limits, const ServoOptions& servo, double w, double command) {
  const TorqueRange t = ServoTorqueRange(limits, servo, w);
  return command >= w ? std::max(0.0, t.upper_n_m) : std::max(0.0, -t.lower_n_m);
}

double ExplicitServoTorque(double inertia, double w, double command, const TorqueRange& range,
                           const ServoOptions& servo, double time_step_s) {
  const double response_s = std::max(time_step_s, servo.velocity_response_s);
  return std::clamp(inertia * (command - w) / response_s, range.lower_n_m, range.upper_n_m);
}

double JointArmature(const ActuatorLimits& limits, const ServoOptions& servo) {
  if (servo.model == ServoModel::kNaoDc) return limits.reflected_inertia_kg_m2 * servo.rotor_inertia_scale;
  return servo.armature_kg_m2;
}

DcJointServo::DcJointServo(const ActuatorLimits& limits, const ServoOptions& servo, double offset_rad)
    : stall_n_m_(limits.stall_torque_n_m * servo.effort_scale),
      no_load_rad_per_s_(limits.no_load_speed_rad_per_s),
      gain_per_rad_(servo.board_gain_per_rad),
      stiffness_(servo.stiffness),
      supply_(servo.supply_ratio),
      efficiency_(servo.gearbox_efficiency),
      half_play_rad_(0.5 * servo.backlash_deg * std::numbers::pi / 180.0),
      coulomb_n_m_(servo.coulomb_friction_n_m),
      viscous_n_m_s_(servo.viscous_friction_n_m_s),
      encoder_step_rad_(servo.encoder_bits > 0 ? 2.0 * std::numbers::pi / std::ldexp(1.0, servo.encoder_bits) : 0.0),
      offset_rad_(offset_rad) {}

double DcJointServo::MeasuredAngle(double angle_rad) const {
  const double q = angle_rad + offset_rad_;
  return encoder_step_rad_ > 0.0 ? std::round(q / encoder_step_rad_) * encoder_step_rad_ : q;
}

double DcJointServo::Torque(double target_rad, double angle_rad, double w, double h) {
  const double duty = std::clamp(gain_per_rad_ * (target_rad - MeasuredAngle(angle_rad)), -1.0, 1.0);
  // The motor's line at joint speed w: τs at rest and full duty, zero at the free speed.
  const double free_speed = supply_ * duty * no_load_rad_per_s_;
  const double back_emf = no_load_rad_per_s_ > 0.0 ? stall_n_m_ / no_load_rad_per_s_ : 0.0;
  const double cap = stiffness_ * stall_n_m_;
  const double motor = std::clamp(back_emf * (free_speed - w), -cap, cap);
  double tau = 0.0;
  if (half_play_rad_ <= 0.0) {
    tau = efficiency_ * motor;
  } else if (gap_rad_ == (motor > 0.0 ? half_play_rad_ : -half_play_rad_)) {
    tau = efficiency_ * motor;  // in contact on the side it pushes towards
  } else {
    // Crossing the play: the motor side runs at its free speed, relative to the joint.
    gap_rad_ = std::clamp(gap_rad_ + h * (free_speed - w), -half_play_rad_, half_play_rad_);
  }
  return tau - coulomb_n_m_ * std::tanh(w / 0.01) - viscous_n_m_s_ * w;
}

std::vector<DcJointServo> MakeDcJointServos(const SimModel& model, const ServoOptions& servo) {
  const std::size_t bodies = model.tree().bodies.size();
  std::vector<double> offset(bodies, 0.0);  // by body: the leg joints' offsets
  const auto offsets = CalibrationOffsetsRad(servo);
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j)
    if (model.body_of_leg_joint()[j] > 0) offset[static_cast<std::size_t>(model.body_of_leg_joint()[j])] = offsets[j];
  std::vector<DcJointServo> out;
  for (std::size_t b = 1; b < bodies; ++b) out.emplace_back(model.limits()[b], servo, offset[b]);
  return out;
}

std::vector<double> CalibrationOffsetsRad(const ServoOptions& servo) {
  std::vector<double> out(gait::kLegJointCount, 0.0);
  for (std::size_t i = 0; i < out.size() && i < servo.calibration_offsets_deg.size(); ++i)
    out[i] = servo.calibration_offsets_deg[i] * std::numbers::pi / 180.0;
  return out;
}

}  // namespace evogait::sim
