// The gait controller: the targets of the leg joints at every control tick, from the genome and,
// in the feedback model, from what the torso's gyrometer reads. One implementation for the trial
// (sim/trial_loop.h), the live robot (live/live_robot.h), and the NAOqi export transcribes these
// equations (export/naoqi_export.h; a test runs both on the same readings).
//
// The open-loop CPG ("cpg"): the targets of cpg.h, BlendedTargets, and nothing read.
//
// The feedback model ("cpg-feedback", beyond the paper), with g the gyrometer's reading in the
// torso frame (rad/s: x roll, y pitch, z yaw) and s the blend factor of cpg.h (0 -> 1 over
// blend_s, so the corrections blend in with the gait):
//   heading   psi       += g_z dt                       (integrated from the gait start; a gyro
//                                                        bias makes it drift, as on the robot)
//   stride    a_L = 1 + clamp(k_h psi, -0.5, 0.5),  a_R = 2 - a_L
//             hip pitch amplitude of the left leg x a_L, of the right leg x a_R: the leg on the
//             outside of an unwanted turn strides longer and turns the robot back
//   balance   AnklePitch (both) += s k_ap g_y
//             AnkleRoll  (both) += s k_ar g_x
//             HipRoll    (both) += s k_hr g_x
// with k_ap = ankle_pitch_gyro_gain_s, k_ar = ankle_roll_gyro_gain_s,
// k_hr = hip_roll_gyro_gain_s, k_h = heading_gain_per_rad. The roll joints of both legs share
// the world's x axis (urdf), so one correction tilts both the same way. The gains' signs are
// the search's to find. Targets are clipped to the joint limits by the servo, not here.
#pragma once

#include <array>

#include "evogait/gait/cpg.h"
#include "evogait/gait/genome.h"

namespace evogait::gait {

// What the controller reads each tick: the gyrometer, torso frame (rad/s).
struct GyroReading {
  std::array<double, 3> rate_rad_per_s{};  // x roll, y pitch, z yaw
};

class GaitController {
 public:
  GaitController(const Genome& genome, double blend_s);
  // Whether it reads the gyrometer (any feedback gain not 0).
  bool closed_loop() const { return closed_loop_; }
  // The targets at gait time t_s, with the gyrometer read this tick and the time since the
  // previous call (the heading's integration step; 0 on the first call).
  LegTargets Targets(double t_s, double dt_s, const GyroReading& gyro);
  double heading_rad() const { return heading_rad_; }

 private:
  GaitPattern pattern_;
  Genome genome_;
  double blend_s_;
  bool closed_loop_;
  double heading_rad_ = 0.0;
};

}  // namespace evogait::gait
