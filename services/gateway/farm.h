// What the gateway needs from the simulator farm: the live workers, and one evaluation on any
// of them. The DDS implementation (dds_farm.h) talks to simulator services; LocalFarm runs
// trials in-process (single-host use and tests).
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "evogait/gait/genome.h"
#include "evogait/sim/options.h"
#include "evogait/sim/sim_model.h"
#include "evogait/sim/trial.h"

namespace evogait::gateway {

struct WorkerInfo {
  std::string worker_id;
  std::string host;
  int capacity = 0;          // trials it runs at once
  int busy = 0;              // trials running now
  long long completed = 0;   // trials finished since it started
  double evaluations_per_s = 0.0;
  double last_seen_s_ago = 0.0;
};

struct FarmEvaluation {
  sim::TrialResult result;
  double wall_time_s = 0.0;
  std::string worker;
  std::optional<nlohmann::json> trajectory;  // sim::ToJson(Trajectory) when recorded
};

class Farm {
 public:
  virtual ~Farm() = default;
  virtual std::vector<WorkerInfo> Workers() = 0;
  // Evaluates one genome on a live worker. Throws Error(kFailedPrecondition) when no worker is
  // live, Error(kResourceExhausted) when no result arrives within timeout_s, Error(kInvalidArgument)
  // when the worker rejects the request.
  virtual FarmEvaluation Evaluate(const gait::Genome& genome, const sim::TrialOptions& options, bool record,
                                  double timeout_s) = 0;
  // Nudges the evolution service after a submission or a cancellation (the database is the
  // source of truth; this only shortens the delay).
  virtual void NotifySubmitted(std::int64_t /*experiment_id*/) {}
  virtual void NotifyCancelled(std::int64_t /*experiment_id*/) {}
};

// Trials on this process's threads, reported as one worker named `worker_id`.
class LocalFarm : public Farm {
 public:
  LocalFarm(std::shared_ptr<const sim::SimModel> model, int threads, std::string worker_id);
  std::vector<WorkerInfo> Workers() override;
  FarmEvaluation Evaluate(const gait::Genome& genome, const sim::TrialOptions& options, bool record,
                          double timeout_s) override;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace evogait::gateway
