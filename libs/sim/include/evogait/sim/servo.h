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

}  // namespace evogait::sim
