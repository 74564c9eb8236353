#include "evogait/gait/controller.h"

#include <algorithm>

namespace evogait::gait {

GaitController::GaitController(const Genome& genome, double blend_s)
    : pattern_(MakePattern(genome)), genome_(genome), blend_s_(blend_s), closed_loop_(ClosedLoop(genome)) {}

LegTargets GaitController::Targets(double t_s, double dt_s, const GyroReading& gyro) {
  if (!closed_loop_) return BlendedTargets(pattern_, t_s, blend_s_);
  const auto& g = gyro.rate_rad_per_s;
  heading_rad_ += g[2] * dt_s;
  const double turn = std::clamp(genome_.heading_gain_per_rad * heading_rad_, -0.5, 0.5);
  LegTargets q = Blend(GaitTargets(pattern_, t_s, {1.0 + turn, 1.0 - turn}), t_s, blend_s_);
  const double s = BlendFactor(t_s, blend_s_);
  for (LegJoint j : {LegJoint::kLAnklePitch, LegJoint::kRAnklePitch}) q[Index(j)] += s * genome_.ankle_pitch_gyro_gain_s * g[1];
  for (LegJoint j : {LegJoint::kLAnkleRoll, LegJoint::kRAnkleRoll}) q[Index(j)] += s * genome_.ankle_roll_gyro_gain_s * g[0];
  for (LegJoint j : {LegJoint::kLHipRoll, LegJoint::kRHipRoll}) q[Index(j)] += s * genome_.hip_roll_gyro_gain_s * g[0];
  return q;
}

}  // namespace evogait::gait
