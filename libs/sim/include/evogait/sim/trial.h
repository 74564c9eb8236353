// One walking trial of one genome, on simulated time only:
//   1. place the robot in the neutral posture (cpg.h) on flat ground and let it settle for
//      settle_s with the servos holding that posture;
//   2. run the gait for duration_s: at every control tick the CPG gives new targets (blended from
//      the neutral posture over blend_s); every physics step the servos act and Bullet steps;
//      after every control tick the torso is sampled for the indicators;
//   3. stop early at a fall; compute indicators and fitness.
// Same model, genome and options -> bit-identical result, on any thread.
#pragma once

#include <optional>
#include <vector>

#include "evogait/gait/genome.h"
#include "evogait/sim/indicators.h"
#include "evogait/sim/options.h"
#include "evogait/sim/sim_model.h"

namespace evogait::sim {

struct TrialResult {
  Indicators indicators;
  double fitness = 0.0;
  double sim_time_s = 0.0;     // simulated time including the settle phase
  long long physics_steps = 0;
  bool fell_during_settle = false;
};

// A recorded trajectory for replay: torso pose and leg joint angles at record_rate_hz.
struct TrajectoryFrame {
  double t_s;                       // simulated time since placement (settle included)
  double position_m[3];             // torso frame origin, world
  double orientation_wxyz[4];       // torso frame orientation, world
  gait::LegTargets joint_angles_rad;
};
struct Trajectory {
  double rate_hz = 0.0;
  double gait_start_s = 0.0;
  std::vector<TrajectoryFrame> frames;
};

TrialResult EvaluateGait(const SimModel& model, const gait::Genome& genome,
                         const TrialOptions& options, Trajectory* record = nullptr);

}  // namespace evogait::sim
