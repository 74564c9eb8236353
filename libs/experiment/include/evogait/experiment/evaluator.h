// Where trials run: the one interface of every caller (the experiment runner, the evolution
// service, the gateway). A caller hands a batch of jobs to an Evaluator and gets each outcome
// back as soon as it is ready. The in-process LocalEvaluator (libs/local_evaluator) runs them
// on a thread pool; the DDS one (services/dds, remote_farm.h) sends them to simulator workers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "evogait/gait/genome.h"
#include "evogait/sim/options.h"
#include "evogait/sim/conditions.h"
#include "evogait/sim/job.h"
#include "evogait/sim/trial_result.h"

namespace evogait::experiment {

// One job (sim/job.h: genome, options, robust, record) of a generation.
struct EvaluationJob : sim::Job {
  std::int64_t experiment_id = 0;  // 0: none (a one-off evaluation)
  int generation = 0;
  int individual = 0;
};

// What came back: the job's result (sim::JobResult: the indicators, every robust condition's,
// the recorded trajectory), where it ran and how long it took.
struct EvaluationOutcome : sim::JobResult {
  double wall_time_s = 0.0;
  std::string worker;
};

// A worker as an evaluator reports it (GET /api/v1/workers).
struct WorkerInfo {
  std::string worker_id;
  std::string host;
  int capacity = 0;          // trials it runs at once
  int busy = 0;              // trials running now
  long long completed = 0;   // trials finished since it started
  double evaluations_per_s = 0.0;
  double last_seen_s_ago = 0.0;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Runs every job and calls on_done(index, outcome) once per job, never concurrently, in any
  // order; returns when all are done. Jobs start in the order given, as workers free up (the
  // runner puts the longest predicted first, dispatch_order.h). If on_done throws, no further
  // callbacks are made and the exception is rethrown after the jobs in flight finish.
  virtual void Evaluate(const std::vector<EvaluationJob>& jobs,
                        const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done) = 0;
  // The workers the jobs run on, as last heard of (none known: empty).
  virtual std::vector<WorkerInfo> Workers() { return {}; }
};

// One job through `evaluator`, returned when done (its errors thrown).
EvaluationOutcome EvaluateOne(Evaluator& evaluator, const sim::Job& job);

}  // namespace evogait::experiment
