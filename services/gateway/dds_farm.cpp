#include "dds_farm.h"

#include "evogait/dds/participant.h"
#include "evogait/dds/remote_farm.h"
#include "evogaitPubSubTypes.h"

namespace evogait::gateway {

struct DdsFarm::Impl {
  dds::Participant participant{"evogait-gateway"};
  dds::Writer<msg::ExperimentCommand, msg::ExperimentCommandPubSubType> commands{participant, dds::topics::kExperimentCommand,
                                                                               dds::QosClass::kCommand};
  dds::RemoteFarm farm;
  dds::RemoteEvaluator evaluator;
  Impl(double timeout_s, double worker_timeout_s)
      : farm(participant, [&] {
          dds::DispatcherOptions o;
          o.worker_timeout_s = worker_timeout_s;
          return o;
        }()),
        evaluator(farm, dds::CallLimits{timeout_s, true, nullptr}) {}
};

DdsFarm::DdsFarm(double timeout_s, double worker_timeout_s) : impl_(std::make_unique<Impl>(timeout_s, worker_timeout_s)) {}

DdsFarm::~DdsFarm() = default;

experiment::Evaluator& DdsFarm::evaluator() { return impl_->evaluator; }

void DdsFarm::NotifySubmitted(std::int64_t experiment_id) {
  msg::ExperimentCommand c;
  c.experiment_id(experiment_id);
  c.command(msg::COMMAND_SUBMITTED);
  impl_->commands.Write(c);
}

void DdsFarm::NotifyCancelled(std::int64_t experiment_id) {
  msg::ExperimentCommand c;
  c.experiment_id(experiment_id);
  c.command(msg::COMMAND_CANCELLED);
  impl_->commands.Write(c);
}

}  // namespace evogait::gateway
