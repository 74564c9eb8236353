// The central pattern generator: how a Genome becomes target angles for the 12 leg joints.
//
// Let phi(t) = 2 pi f t, with f = frequency_hz, t the gait time in seconds (0 at gait start).
// Angles below are in radians; genes in degrees are converted. For the RIGHT leg:
//
//   HipYawPitch(t) = 0                                       (held; the paper removes hip yaw)
//   HipPitch(t)    = gamma_h + A_h sin(phi)                   (hip pitch is the phase reference)
//   KneePitch(t)   = gamma_k + A_k sin(phi + beta_k)
//   AnklePitch(t)  = gamma_a + A_a sin(phi + beta_a)
//   HipRoll(t)     = sigma sin(phi + pi/2)                    (swing: lateral sway)
//   AnkleRoll(t)   = -HipRoll(t)                              (keeps the sole parallel to the torso)
//
//   sigma = (swing_amplitude / 100) * kMaxSwingRollDeg, i.e. swing_amplitude is a percentage of
//   a 20 deg roll, just inside the hip roll joint's 21.7 deg inward limit.
//
// The offsets gamma are absolute joint angles measured from the joint's zero (the zero pose has
// straight legs and every joint frame aligned with the torso): the example genome's
// hip -25 / knee 40 / ankle -20 deg is a slight crouch. Amplitudes A, phases beta and the swing
// phase are relative to the hip pitch oscillation, so one frequency and the hip phase drive
// every joint and the swing of hip and ankle roll stays coordinated with the step.
//
// The LEFT leg is the right leg half a period later, mirrored in the sagittal plane:
//   pitch joints:  q_L(t) =  q_R(t - T/2)       (T = 1/f)
//   roll joints:   q_L(t) = -q_R(t - T/2)       (roll axes are mirror images)
// so both hips roll the same way at the same time and the torso sways over the stance foot.
// The sway phase pi/2 puts the torso over the left foot when the right hip swings forward
// (HipPitch decreasing, the right leg in its swing phase).
//
// Targets are clipped to the joint limits by the servo (see sim/servo.h), not here.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "evogait/gait/genome.h"

namespace evogait::gait {

enum class LegJoint : std::size_t {
  kLHipYawPitch,
  kLHipRoll,
  kLHipPitch,
  kLKneePitch,
  kLAnklePitch,
  kLAnkleRoll,
  kRHipYawPitch,
  kRHipRoll,
  kRHipPitch,
  kRKneePitch,
  kRAnklePitch,
  kRAnkleRoll,
};
inline constexpr std::size_t kLegJointCount = 12;
using LegTargets = std::array<double, kLegJointCount>;  // rad, indexed by LegJoint

// URDF joint name of each LegJoint.
std::string_view LegJointName(LegJoint j);
inline constexpr std::size_t Index(LegJoint j) { return static_cast<std::size_t>(j); }

inline constexpr double kMaxSwingRollDeg = 20.0;

// The neutral standing posture every trial starts from: a slight crouch with flat feet
// (hip -20, knee 40, ankle -20 deg; rolls and yaw 0).
LegTargets NeutralPosture();

// The genome in radians, ready to evaluate at any time.
struct GaitPattern {
  double omega_rad_per_s;
  double hip_amplitude_rad, hip_offset_rad;
  double knee_amplitude_rad, knee_phase_rad, knee_offset_rad;
  double ankle_amplitude_rad, ankle_phase_rad, ankle_offset_rad;
  double swing_roll_rad;
};
GaitPattern MakePattern(const Genome& g);

// Targets of the gait at gait time t_s (the equations above).
LegTargets GaitTargets(const GaitPattern& p, double t_s);
// The same with each leg's hip pitch amplitude scaled (left, right); {1, 1} is GaitTargets.
LegTargets GaitTargets(const GaitPattern& p, double t_s, const std::array<double, 2>& hip_amplitude_scale);

// Targets while blending from the neutral posture into the gait: for t_s < blend_s the target
// is neutral + s (gait(t) - neutral) with s = smoothstep(t_s / blend_s) = 3u^2 - 2u^3;
// from blend_s on it is the gait. blend_s <= 0 starts the gait at once.
LegTargets BlendedTargets(const GaitPattern& p, double t_s, double blend_s);
// The blend factor s at gait time t_s (1 from blend_s on), and the blend of these gait targets.
double BlendFactor(double t_s, double blend_s);
LegTargets Blend(const LegTargets& gait, double t_s, double blend_s);

}  // namespace evogait::gait
