#include "evogait/sim/servo.h"

#include <algorithm>

namespace evogait::sim {

double ClipToLimits(double target_rad, const ActuatorLimits& limits) {
  return std::clamp(target_rad, limits.lower_rad, limits.upper_rad);
}

double ServoVelocityCommand(double target_rad, double angle_rad, double gain_per_s, const ActuatorLimits& limits) {
  const double v = gain_per_s * (target_rad - angle_rad);
  return std::clamp(v, -limits.velocity_rad_per_s, limits.velocity_rad_per_s);
}

double ServoTorqueLimit(const ActuatorLimits& limits, double effort_scale) { return limits.effort_n_m * effort_scale; }

}  // namespace evogait::sim
