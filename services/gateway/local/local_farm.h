// In-process evaluation for single-host use and tests: the farm is this process's own thread
// pool, reported as one worker. The only part of the gateway that runs physics; a separate
// target (evogait_gateway_local) that the gateway executable links only when built with
// EVOGAIT_GATEWAY_LOCAL.
#pragma once

#include <memory>
#include <string>

#include "evogait/sim/sim_model.h"
#include "farm.h"

namespace evogait::gateway {

class LocalFarm : public Farm {
 public:
  LocalFarm(std::shared_ptr<const sim::SimModel> model, int threads, std::string worker_id);
  ~LocalFarm() override;
  std::vector<WorkerInfo> Workers() override;
  // Waits up to timeout_s for a free thread (Error(kResourceExhausted) if none frees up), then
  // for the trial to finish.
  FarmEvaluation Evaluate(const gait::Genome& genome, const sim::TrialOptions& options, bool record,
                          double timeout_s) override;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace evogait::gateway
