#include "evogait/gait/cpg.h"

#include <cmath>
#include <numbers>

namespace evogait::gait {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kPi = std::numbers::pi;
}  // namespace

std::string_view LegJointName(LegJoint j) {
  static constexpr std::array<std::string_view, kLegJointCount> names = {
      "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
      "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll"};
  return names[Index(j)];
}

LegTargets NeutralPosture() {
  LegTargets q{};
  for (auto [hip, knee, ankle] : {std::array{LegJoint::kLHipPitch, LegJoint::kLKneePitch,
                                             LegJoint::kLAnklePitch},
                                  std::array{LegJoint::kRHipPitch, LegJoint::kRKneePitch,
                                             LegJoint::kRAnklePitch}}) {
    q[Index(hip)] = -20.0 * kDegToRad;
    q[Index(knee)] = 40.0 * kDegToRad;
    q[Index(ankle)] = -20.0 * kDegToRad;
  }
  return q;
}

GaitPattern MakePattern(const Genome& g) {
  GaitPattern p{};
  p.omega_rad_per_s = 2.0 * kPi * g.frequency_hz;
  p.hip_amplitude_rad = g.hip_pitch_amplitude_deg * kDegToRad;
  p.hip_offset_rad = g.hip_pitch_offset_deg * kDegToRad;
  p.knee_amplitude_rad = g.knee_pitch_amplitude_deg * kDegToRad;
  p.knee_phase_rad = g.knee_pitch_phase_rad;
  p.knee_offset_rad = g.knee_pitch_offset_deg * kDegToRad;
  p.ankle_amplitude_rad = g.ankle_pitch_amplitude_deg * kDegToRad;
  p.ankle_phase_rad = g.ankle_pitch_phase_rad;
  p.ankle_offset_rad = g.ankle_pitch_offset_deg * kDegToRad;
  p.swing_roll_rad = g.swing_amplitude / 100.0 * kMaxSwingRollDeg * kDegToRad;
  return p;
}

LegTargets GaitTargets(const GaitPattern& p, double t_s) { return GaitTargets(p, t_s, {1.0, 1.0}); }

LegTargets GaitTargets(const GaitPattern& p, double t_s, const std::array<double, 2>& hip_amplitude_scale) {
  LegTargets q{};
  const double phi_r = p.omega_rad_per_s * t_s;
  const double phi_l = phi_r - kPi;  // half a period later
  auto leg = [&](double phi, double roll_sign, double hip_scale, LegJoint yaw, LegJoint hip_roll, LegJoint hip,
                 LegJoint knee, LegJoint ankle, LegJoint ankle_roll) {
    q[Index(yaw)] = 0.0;
    q[Index(hip)] = p.hip_offset_rad + hip_scale * p.hip_amplitude_rad * std::sin(phi);
    q[Index(knee)] = p.knee_offset_rad + p.knee_amplitude_rad * std::sin(phi + p.knee_phase_rad);
    q[Index(ankle)] =
        p.ankle_offset_rad + p.ankle_amplitude_rad * std::sin(phi + p.ankle_phase_rad);
    const double roll = roll_sign * p.swing_roll_rad * std::sin(phi + kPi / 2.0);
    q[Index(hip_roll)] = roll;
    q[Index(ankle_roll)] = -roll;
  };
  leg(phi_r, 1.0, hip_amplitude_scale[1], LegJoint::kRHipYawPitch, LegJoint::kRHipRoll, LegJoint::kRHipPitch,
      LegJoint::kRKneePitch, LegJoint::kRAnklePitch, LegJoint::kRAnkleRoll);
  leg(phi_l, -1.0, hip_amplitude_scale[0], LegJoint::kLHipYawPitch, LegJoint::kLHipRoll, LegJoint::kLHipPitch,
      LegJoint::kLKneePitch, LegJoint::kLAnklePitch, LegJoint::kLAnkleRoll);
  return q;
}

double BlendFactor(double t_s, double blend_s) {
  if (blend_s <= 0.0 || t_s >= blend_s) return 1.0;
  const double u = t_s < 0.0 ? 0.0 : t_s / blend_s;
  return u * u * (3.0 - 2.0 * u);
}

LegTargets Blend(const LegTargets& gait, double t_s, double blend_s) {
  if (blend_s <= 0.0 || t_s >= blend_s) return gait;
  const double s = BlendFactor(t_s, blend_s);
  const LegTargets neutral = NeutralPosture();
  LegTargets out = gait;
  for (std::size_t i = 0; i < kLegJointCount; ++i) out[i] = neutral[i] + s * (gait[i] - neutral[i]);
  return out;
}

LegTargets BlendedTargets(const GaitPattern& p, double t_s, double blend_s) {
  return Blend(GaitTargets(p, t_s), t_s, blend_s);
}

}  // namespace evogait::gait
