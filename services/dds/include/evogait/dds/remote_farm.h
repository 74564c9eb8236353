// The simulator farm over DDS: every trial a service sends to simulator workers goes through
// one RemoteFarm, the one scheduler (dispatcher.h) of the evolution service and the gateway.
//
// It hears the workers' status heartbeats, keeps each live worker full (capacity + prefetch),
// sends every trial as an evaluation request addressed to one worker, and hands each result to
// the call that is waiting for it. Concurrent calls share the workers fairly (round robin). A
// worker that falls silent has its trials sent to others; one that never got a request has it
// sent again; late duplicates are ignored. Calls are experiment::Evaluator's, through
// RemoteEvaluator, with limits of their own: a deadline, whether to fail at once when no
// worker is live (the gateway) or to wait for one (the evolution service), and a stop request.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "evogait/dds/dispatcher.h"
#include "evogait/experiment/evaluator.h"

namespace evogait::dds {

class Participant;

// Thrown out of an evaluation whose stop request said so.
struct EvaluationStopped {};

struct CallLimits {
  double timeout_s = 0.0;      // > 0: Error(kDeadlineExceeded) when the call is not done by then
  bool need_workers = false;   // Error(kUnavailable) while no worker is live, instead of waiting
  std::function<bool()> stop;  // polled; true: EvaluationStopped
};

class RemoteFarm {
 public:
  RemoteFarm(Participant& participant, DispatcherOptions options = {});
  ~RemoteFarm();
  RemoteFarm(const RemoteFarm&) = delete;
  RemoteFarm& operator=(const RemoteFarm&) = delete;

  // Runs the jobs on the workers and calls on_done(index, outcome) once per job on the calling
  // thread, in any order. A worker's refusal (or a result this version cannot read) is thrown
  // as its Error; the call's other trials are then dropped.
  void Evaluate(const std::vector<experiment::EvaluationJob>& jobs,
                const std::function<void(std::size_t, const experiment::EvaluationOutcome&)>& on_done,
                const CallLimits& limits);
  // Every worker heard from within the worker timeout, of any protocol version.
  std::vector<experiment::WorkerInfo> Workers();
  std::size_t live_workers();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A RemoteFarm as an experiment::Evaluator, with the limits of its calls.
class RemoteEvaluator : public experiment::Evaluator {
 public:
  RemoteEvaluator(RemoteFarm& farm, CallLimits limits) : farm_(farm), limits_(std::move(limits)) {}
  void Evaluate(const std::vector<experiment::EvaluationJob>& jobs,
                const std::function<void(std::size_t, const experiment::EvaluationOutcome&)>& on_done) override {
    farm_.Evaluate(jobs, on_done, limits_);
  }
  std::vector<experiment::WorkerInfo> Workers() override { return farm_.Workers(); }

 private:
  RemoteFarm& farm_;
  CallLimits limits_;
};

}  // namespace evogait::dds
