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

}  // namespace evogait::sim
