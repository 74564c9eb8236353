// In-process evaluation for single-host use and tests: the farm is this process's own thread
// pool (experiment::LocalEvaluator), reported as one worker. The only part of the gateway that
// runs physics; a separate target (evogait_gateway_local) that the gateway executable links
// only when built with EVOGAIT_GATEWAY_LOCAL.
#pragma once

#include <memory>
#include <string>

#include "evogait/local_evaluator/local_evaluator.h"
#include "evogait/sim/sim_model.h"
#include "farm.h"

namespace evogait::gateway {

class LocalFarm : public Farm {
 public:
  LocalFarm(std::shared_ptr<const sim::SimModel> model, int threads, std::string worker_id)
      : evaluator_(std::move(model), threads, std::move(worker_id)) {}
  experiment::Evaluator& evaluator() override { return evaluator_; }

 private:
  experiment::LocalEvaluator evaluator_;
};

}  // namespace evogait::gateway
