// In-process evaluation: trials on this process's threads (evogait-evolve, benchmarks, tests).
// The only part of the experiment machinery that runs physics.
#pragma once

#include <memory>
#include <string>

#include "evogait/common/thread_pool.h"
#include "evogait/experiment/evaluator.h"
#include "evogait/sim/sim_model.h"

namespace evogait::experiment {

// Runs one job on this thread: the trial (or the robust set of trials) and its wall time.
EvaluationOutcome RunJob(const sim::SimModel& model, const EvaluationJob& job,
                         const std::string& worker);

// Trials on a pool of `threads` threads of this process, sharing one model. on_done runs on
// the thread that called Evaluate.
class LocalEvaluator : public Evaluator {
 public:
  LocalEvaluator(std::shared_ptr<const sim::SimModel> model, int threads, std::string worker_name);
  ~LocalEvaluator() override;
  void Evaluate(const std::vector<EvaluationJob>& jobs,
                const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done) override;
  // This process as one worker: its threads, the jobs running and finished, its host.
  std::vector<WorkerInfo> Workers() override;

 private:
  struct Counters;
  std::shared_ptr<const sim::SimModel> model_;
  std::string worker_;
  std::unique_ptr<Counters> counters_;
  std::unique_ptr<ThreadPool> pool_;  // last: its threads stop before the rest goes
};

}  // namespace evogait::experiment
