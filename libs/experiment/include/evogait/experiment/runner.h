// Runs one stored experiment to its end: the optimiser asks for a generation, the evaluator
// tries every genome not yet stored, each result is written to the database the moment it
// arrives, the generation is told back and logged.
//
// Resume is replay: the optimiser is re-created from the stored configuration and seed, and
// every generation whose evaluations are already stored is told their stored fitness instead
// of running again. Optimisers are deterministic given the fitness they are told and trials are
// deterministic, so an experiment resumed after kill -9 at any moment asks for exactly the
// same genomes, stores no evaluation twice and loses none, and ends with the same best genome
// as a run never interrupted.
//
// A genome the experiment has already evaluated (an elite, a duplicate) is not simulated again:
// its stored indicators are copied into a new row with worker "cache". Not under robust
// scoring or start noise, where every individual's seed draws new conditions: there an elite
// is re-tested under fresh conditions every generation.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "evogait/common/worker_names.h"
#include "evogait/experiment/evaluator.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/store/store.h"

namespace evogait::experiment {

struct Progress {
  int generation = 0;        // the generation being evaluated (0-based)
  int generations = 0;
  long long done = 0;        // evaluations stored
  long long total = 0;
  double best_fitness = 0.0;
  double evaluations_per_s = 0.0;  // this process, since it started (wall clock; display only)
  double eta_s = 0.0;
};

enum class RunOutcome { kCompleted, kStopped };

struct RunHooks {
  std::function<void(const Progress&)> on_progress;  // after every stored evaluation
  std::function<bool()> should_stop;                  // polled after every evaluation
};

// Runs or resumes experiment `id` (queued, running or failed). Sets its status to running, and
// to completed at the end, each by a guarded transition; on a stop request, or when the
// experiment was cancelled or finished by someone else, returns kStopped leaving the status to
// whoever changed it. Throws Error for a
// missing experiment, an invalid stored configuration, or stored rows that contradict the
// replay (the experiment is then marked failed).
RunOutcome RunExperiment(store::Store& store, std::int64_t id, Evaluator& evaluator, const RunHooks& hooks = {});

// The configuration an experiment was stored with; throws Error(kInvalidArgument) if it no
// longer parses.
ExperimentConfig StoredConfig(const store::ExperimentRow& row);

// The store row of one outcome.
store::EvaluationRow MakeRow(std::int64_t experiment_id, const EvaluationJob& job, const EvaluationOutcome& out);

// JSON summary of an experiment: id, name, status, evaluations and the best genome with its
// indicators and fitness.
nlohmann::json Summary(const store::Store& store, std::int64_t id);
nlohmann::json EvaluationToJson(const store::EvaluationRow& row);

}  // namespace evogait::experiment
