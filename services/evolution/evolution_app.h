// The evolution service: owns the experiment lifecycle. It picks up every queued or unfinished
// experiment from the database, runs its optimiser (one thread per experiment, the shared
// experiment runner), dispatches its trials to the live simulator workers over DDS keeping
// each one full, and writes every result to SQLite the moment it arrives.
//
// Failures: a silent worker (no status heartbeat for worker_timeout_s) is dead and its trials
// go to other workers; late duplicates are ignored; the database's uniqueness makes every
// result stored once. Killed itself, the service resumes every unfinished experiment on
// restart with the runner's replay (same seed, same result).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "dispatcher.h"
#include "evogait/experiment/evaluator.h"
#include "evogait/store/store.h"

namespace evogait::evolution {

struct EvolutionConfig {
  std::string db_path;
  double poll_period_s = 1.0;  // how often the database is scanned for new or cancelled experiments
  DispatcherOptions dispatcher;
};

class EvolutionApp {
 public:
  explicit EvolutionApp(EvolutionConfig config);
  ~EvolutionApp();
  void Run();  // until Stop()
  void Stop();

 private:
  struct Dds;
  struct Run_;
  class RemoteEvaluator;
  friend class RemoteEvaluator;

  void StartExperiment(std::int64_t id);
  void ScanDatabase();
  void Dispatch();
  void OnResult(const void* result);  // msg::EvaluationResult
  static double Now();

  EvolutionConfig config_;
  std::unique_ptr<store::Store> scan_store_;  // the main loop's connection (scans only)
  std::unique_ptr<Dds> dds_;
  std::mutex mutex_;  // guards dispatcher_, jobs_, runs_
  Dispatcher dispatcher_;
  std::map<TaskKey, experiment::EvaluationJob> jobs_;
  std::map<std::int64_t, std::shared_ptr<Run_>> runs_;
  std::atomic<bool> stop_{false};
  std::condition_variable wake_;
};

}  // namespace evogait::evolution
