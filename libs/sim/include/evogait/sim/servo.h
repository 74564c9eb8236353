// The servo law, shared by every engine: a position target held between control ticks, and in
// every physics step a velocity command gain * (target - angle), capped at the joint's velocity
// limit, which the engine realises with a torque inside the range ServoTorqueRange gives.
//
// The torque range is the joint's DC motor at full supply voltage, seen through its gearbox:
// with tau_s = stall torque * gearbox efficiency and w0 = no-load speed, a motor turning at w
// (joint side) can give any torque in [tau_s (-1 - w / w0), tau_s (1 - w / w0)]: the full stall
// torque at rest, nothing forwards at the no-load speed, more than the stall torque when
// braking. The joint's continuous limit (the URDF effort) clips it to [-effort, effort]. Both
// ends scale with effort_scale. Where the two constraints leave no torque (a joint driven past
// w0 by load) the range is the one torque the motor gives, the braking end of the line.
#pragma once

#include <vector>

#include "evogait/sim/options.h"
#include "evogait/sim/sim_model.h"

namespace evogait::sim {

struct TorqueRange {
  double lower_n_m, upper_n_m;
};

// Clips a target into the joint's limits.
double ClipToLimits(double target_rad, const ActuatorLimits& limits);
// The servo's velocity command: gain * (target - angle), capped at the velocity limit.
double ServoVelocityCommand(double target_rad, double angle_rad, double gain_per_s, const ActuatorLimits& limits);
// The torques the joint's motor can give at this joint speed (see above). With
// servo.torque_speed_limit off: [-effort, effort] * effort_scale at any speed.
TorqueRange ServoTorqueRange(const ActuatorLimits& limits, const ServoOptions& servo, double joint_speed_rad_per_s);
// The largest torque magnitude the servo may use while driving the joint from speed w towards
// the commanded speed: the range's upper end if the command is faster (in the positive sense),
// else its lower end; never negative. For engines whose motor rows take one symmetric bound.
double ServoTorqueBound(const ActuatorLimits& limits, const ServoOptions& servo, double joint_speed_rad_per_s,
                        double commanded_speed_rad_per_s);
// The explicit servo's torque, the same in every engine: the torque that brings a joint of this
// inertia (about its axis, armature included) from its speed to the commanded one within the
// step, or within servo.velocity_response_s if that is longer, clipped to `range`.
double ExplicitServoTorque(double inertia_kg_m2, double joint_speed_rad_per_s,
                           double commanded_speed_rad_per_s, const TorqueRange& range,
                           const ServoOptions& servo, double time_step_s);

// The rotor inertia an engine adds to the joint (its armature): servo.armature_kg_m2, or with
// the "nao-dc" model the joint's own motor's N² J times servo.rotor_inertia_scale.
double JointArmature(const ActuatorLimits& limits, const ServoOptions& servo);

// One joint of the "nao-dc" servo model (docs/concepts/actuators.md "The Nao's motor"), the same
// in every engine. Every physics step:
//   encoder     q_meas = the angle plus the joint's calibration offset, quantised to
//               2π / 2^encoder_bits (the Nao's 12-bit magnetic encoder on the joint);
//   board       duty d = clip(board_gain · (target − q_meas), −1, 1), no integrator;
//   DC motor    τm = τs · supply_ratio · d − (τs / ω0) · ω: its stall torque at full duty, the
//               back-EMF's damping at joint speed ω; capped at ± stiffness · τs;
//   gears       τ = efficiency · τm once the gears are in contact. Their play (backlash_deg) is a
//               gap the motor side crosses at its free speed for the duty, relative to the
//               joint, transmitting nothing; then Coulomb (smoothed over 0.01 rad/s) and viscous
//               friction on the joint.
// τs and ω0 are the joint's motor through its gearbox (ActuatorLimits); the rotor's inertia is the
// engine's armature (JointArmature). The joint's URDF velocity and effort limits do not clip it:
// the motor's own line limits both.
class DcJointServo {
 public:
  DcJointServo(const ActuatorLimits& limits, const ServoOptions& servo, double calibration_offset_rad);
  // The joint torque over this step of h seconds; advances the gears' play.
  double Torque(double target_rad, double angle_rad, double speed_rad_per_s, double h);
  // What the encoder reads at this angle (the board's view).
  double MeasuredAngle(double angle_rad) const;
  // Where the motor side stands in the play: −backlash/2 .. backlash/2 (rad).
  double gap_rad() const { return gap_rad_; }

 private:
  double stall_n_m_, no_load_rad_per_s_;
  double gain_per_rad_, stiffness_, supply_, efficiency_;
  double half_play_rad_, coulomb_n_m_, viscous_n_m_s_;
  double encoder_step_rad_, offset_rad_;
  double gap_rad_ = 0.0;  // motor side minus joint, inside the play
};

// The calibration offset of each leg joint, in radians, in the gait's order (all 0 when the
// servo names none).
std::vector<double> CalibrationOffsetsRad(const ServoOptions& servo);
// The nao-dc servo of every joint of the model's tree, index = body - 1, each with its leg
// joint's calibration offset (what both engines hold).
std::vector<DcJointServo> MakeDcJointServos(const SimModel& model, const ServoOptions& servo);

}  // namespace evogait::sim
