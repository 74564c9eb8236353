// The simulator farm over DDS: live workers from their status heartbeats, one-off evaluations
// sent to the least loaded live worker, and experiment commands to the evolution service.
#pragma once

#include <memory>
#include <string>

#include "farm.h"

namespace evogait::gateway {

class DdsFarm : public Farm {
 public:
  explicit DdsFarm(double worker_timeout_s = 3.0);
  ~DdsFarm() override;
  std::vector<WorkerInfo> Workers() override;
  FarmEvaluation Evaluate(const gait::Genome& genome, const sim::TrialOptions& options, bool record,
                          double timeout_s) override;
  void NotifySubmitted(std::int64_t experiment_id) override;
  void NotifyCancelled(std::int64_t experiment_id) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evogait::gateway
