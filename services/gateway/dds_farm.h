// The simulator farm over DDS: the gateway's on-demand trials through the shared scheduler
// (dds/remote_farm.h), failing at once when no worker is live, and experiment commands to the
// evolution service.
#pragma once

#include <memory>

#include "farm.h"

namespace evogait::gateway {

class DdsFarm : public Farm {
 public:
  // timeout_s: how long one on-demand call may take (the gateway's --evaluation-timeout).
  explicit DdsFarm(double timeout_s, double worker_timeout_s = 3.0);
  ~DdsFarm() override;
  experiment::Evaluator& evaluator() override;
  void NotifySubmitted(std::int64_t experiment_id) override;
  void NotifyCancelled(std::int64_t experiment_id) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evogait::gateway
