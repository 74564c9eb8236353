// The servo law, shared by every engine: a position target held between control ticks, and in
// every physics step a velocity command gain * (target - angle), capped at the joint's velocity
// limit, which the engine realises with a torque capped at the joint's effort limit.
#pragma once

#include "evogait/sim/sim_model.h"

namespace evogait::sim {

// Clips a target into the joint's limits.
double ClipToLimits(double target_rad, const ActuatorLimits& limits);
// The servo's velocity command: gain * (target - angle), capped at the velocity limit.
double ServoVelocityCommand(double target_rad, double angle_rad, double gain_per_s, const ActuatorLimits& limits);
// The torque limit of a joint's servo: its effort limit times the options' effort_scale.
double ServoTorqueLimit(const ActuatorLimits& limits, double effort_scale);

}  // namespace evogait::sim
