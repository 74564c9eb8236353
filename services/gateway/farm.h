// What the gateway needs from the simulator farm: an evaluator for its on-demand trials
// (POST /evaluations, crosschecks, trajectory replays), the one interface every caller of
// trials uses (experiment/evaluator.h), and a way to nudge the evolution service. The DDS
// implementation (dds_farm.h) sends the trials to simulator services through the shared
// scheduler (dds/remote_farm.h); LocalFarm (local/local_farm.h, its own target, linked only
// when asked) runs them in-process.
#pragma once

#include <cstdint>

#include "evogait/experiment/evaluator.h"

namespace evogait::gateway {

using WorkerInfo = experiment::WorkerInfo;

class Farm {
 public:
  virtual ~Farm() = default;
  // The on-demand trials' evaluator and its workers. A worker that falls silent during an
  // evaluation (killed, its host lost) hands it to another live one. Errors: kUnavailable when
  // no worker is live (or none is left), kDeadlineExceeded when no result arrives within the
  // gateway's evaluation timeout, and the worker's own code (e.g. kInvalidArgument,
  // kUnsupportedVersion) when it refuses the request.
  virtual experiment::Evaluator& evaluator() = 0;
  // Nudges the evolution service after a submission or a cancellation (the database is the
  // source of truth; this only shortens the delay).
  virtual void NotifySubmitted(std::int64_t /*experiment_id*/) {}
  virtual void NotifyCancelled(std::int64_t /*experiment_id*/) {}
};

}  // namespace evogait::gateway
