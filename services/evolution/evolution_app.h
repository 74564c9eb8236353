// The evolution service: owns the experiment lifecycle. It picks up every queued or unfinished
// experiment from the database, runs its optimiser (one thread per experiment, the shared
// experiment runner), sends its trials to the live simulator workers through the shared
// scheduler (dds/remote_farm.h), and writes every result to SQLite the moment it arrives.
//
// Two or more services may share one database: each runs only the experiments whose lease it
// holds (store.h AcquireLease), renews its leases every lease_s / 3, and gives them up when it
// stops or an experiment ends. A service killed outright stops renewing; once its leases
// expire another service takes its experiments and resumes them. A service that cannot renew
// a lease for lease_s (it lost the database, or another took the lease) stops that
// experiment's thread, so at most one service runs an experiment at a time.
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

#include "evogait/dds/dispatcher.h"
#include "evogait/store/store.h"

namespace evogait::evolution {

struct EvolutionConfig {
  std::string db_path;
  double poll_period_s = 1.0;  // how often the database is scanned for new or cancelled experiments
  double lease_s = 15.0;       // how long a lease lasts unrenewed: the takeover time after a kill
  std::string owner;           // this service in the leases; empty: host:pid:random
  dds::DispatcherOptions dispatcher;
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

  void StartExperiment(std::int64_t id);
  void ScanDatabase();
  void RenewLeases();
  static double Now();

  EvolutionConfig config_;
  std::unique_ptr<store::Store> scan_store_;  // the main loop's connection (scans only)
  std::unique_ptr<Dds> dds_;
  std::mutex mutex_;  // guards runs_ and retry_after_
  std::map<std::int64_t, std::shared_ptr<Run_>> runs_;
  static constexpr double kRetryAfterErrorS = 10;
  std::map<std::int64_t, double> retry_after_;  // experiment -> Now() before which it is not restarted
  std::atomic<bool> stop_{false};
  double last_renewal_ = 0;
  std::condition_variable wake_;
};

}  // namespace evogait::evolution
