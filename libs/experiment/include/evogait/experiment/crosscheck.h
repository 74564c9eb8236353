// A gait judged by both engines, the one way every caller does it (the runner's crosscheck of
// an experiment's best, POST /evaluations/{id}/crosscheck, `evogait-sim crosscheck`): the same
// genome and trial options run recorded in Bullet and in MuJoCo on an Evaluator (the same
// robot model, servo law, timeline and indicators), and their agreement (sim/agreement.h).
#pragma once

#include <cstdint>
#include <vector>

#include "evogait/experiment/evaluator.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/agreement.h"
#include "evogait/sim/options.h"
#include "evogait/store/store.h"

namespace evogait::experiment {

// The two recorded jobs of a crosscheck, Bullet first (options.engine is ignored).
std::vector<EvaluationJob> CrosscheckJobs(const gait::Genome& genome, const sim::TrialOptions& options);
// The crosscheck from the outcomes of those two jobs; Error(kInternal) if one came back without
// its trajectory.
sim::CrosscheckResult CrosscheckOf(const EvaluationOutcome& bullet, const EvaluationOutcome& mujoco);
// Both jobs on `evaluator`, compared.
sim::CrosscheckResult Crosscheck(Evaluator& evaluator, const gait::Genome& genome, const sim::TrialOptions& options);
// The store row of a crosscheck of evaluation `evaluation_id`.
store::CrosscheckRow CrosscheckRowOf(std::int64_t evaluation_id, const sim::CrosscheckResult& c);

}  // namespace evogait::experiment
