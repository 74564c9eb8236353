// The trial timeline, engine-neutral: on any Engine (engine.h),
//   1. place the robot in the neutral posture (cpg.h) on flat ground and let it settle for
//      settle_s with the servos holding that posture;
//   2. run the gait for duration_s: at every control tick the CPG gives new targets (blended from
//      the neutral posture over blend_s); every physics step the servos act and the engine steps;
//      after every control tick the torso and the soles are sampled for the indicators;
//   3. stop early at a fall; compute indicators and fitness.
// The same code runs every engine, so the two engines' indicators mean the same thing.
#pragma once

#include "evogait/gait/genome.h"
#include "evogait/sim/engine.h"
#include "evogait/sim/options.h"
#include "evogait/sim/trial_result.h"

namespace evogait::sim {

// Runs one trial on a freshly made engine (its time at 0).
TrialResult RunTrial(Engine& world, const gait::Genome& genome, const TrialOptions& options,
                     Trajectory* record = nullptr);

}  // namespace evogait::sim
