#include "evogait/dds/participant.h"

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace evogait::dds {
namespace {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string ProfileName(QosClass q, bool writer) {
  const char* base = q == QosClass::kReliable ? "evogait.reliable."
                     : q == QosClass::kState  ? "evogait.state."
                     : q == QosClass::kRos2   ? "evogait.ros2."
                                              : "evogait.command.";
  return std::string(base) + (writer ? "writer" : "reader");
}

// The same QoS as the XML profiles, for processes started without a profile file. Writers
// and readers share everything but the writer-only timing (heartbeat, blocking, announcements).
template <typename Qos>
void SetCommonQos(Qos& q, QosClass c) {
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  auto limits = [&](int instances, int per_instance) {
    q.resource_limits().max_samples = instances * per_instance;
    q.resource_limits().max_instances = instances;
    q.resource_limits().max_samples_per_instance = per_instance;
  };
  switch (c) {
    case QosClass::kReliable:
      // Several samples per request id: a client that reuses an id while the first result is
      // still unacknowledged (a reader that died but has not yet timed out) still gets its answer.
      q.history().kind = KEEP_ALL_HISTORY_QOS;
      limits(2048, 4);
      break;
    case QosClass::kState:
      q.history().kind = KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      limits(256, 1);
      q.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
      q.liveliness().kind = AUTOMATIC_LIVELINESS_QOS;
      q.liveliness().lease_duration = eprosima::fastrtps::Duration_t(3, 0);
      break;
    case QosClass::kCommand:
      q.history().kind = KEEP_LAST_HISTORY_QOS;
      q.history().depth = 64;
      break;
    case QosClass::kRos2:
      q.history().kind = KEEP_LAST_HISTORY_QOS;
      q.history().depth = 10;
      q.durability().kind = VOLATILE_DURABILITY_QOS;
      break;
  }
}

DataWriterQos CodedWriterQos(QosClass c) {
  DataWriterQos w = DATAWRITER_QOS_DEFAULT;
  SetCommonQos(w, c);
  w.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
  if (c == QosClass::kReliable) w.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(1, 0);
  if (c == QosClass::kState) w.liveliness().announcement_period = eprosima::fastrtps::Duration_t(1, 0);
  return w;
}

DataReaderQos CodedReaderQos(QosClass c) {
  DataReaderQos r = DATAREADER_QOS_DEFAULT;
  SetCommonQos(r, c);
  return r;
}

}  // namespace

ReturnCode_t Participant::ReturnCodeOk() { return ReturnCode_t::RETCODE_OK; }

Participant::Participant(const std::string& name, int domain_id) {
  if (domain_id < 0) {
    const char* env = std::getenv("EVOGAIT_DDS_DOMAIN");
    domain_id = env ? std::atoi(env) : 0;
  }
  auto* factory = DomainParticipantFactory::get_instance();
  // Profiles must be loaded before any default QoS is read.
  factory->load_profiles();
  DomainParticipantQos pq;
  profiles_loaded_ = factory->get_participant_qos_from_profile("evogait.participant", pq) == ReturnCode_t::RETCODE_OK;
  if (!profiles_loaded_) pq = PARTICIPANT_QOS_DEFAULT;
  pq.name(name);
  participant_ = factory->create_participant(static_cast<DomainId_t>(domain_id), pq);
  if (!participant_) throw Error(ErrorCode::kInternal, "dds: cannot create the domain participant (check FASTRTPS_DEFAULT_PROFILES_FILE)");
  // Registered before any endpoint: a writer filters for a discovered reader of this class only
  // if its own participant knows the class.
  if (participant_->register_content_filter_factory(
          kWorkerFilterClass, &WorkerFilterFactory::Instance()) != ReturnCode_t::RETCODE_OK)
    throw Error(ErrorCode::kInternal, "dds: cannot register the worker filter");
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw Error(ErrorCode::kInternal, "dds: cannot create publisher or subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

DataWriter* Participant::CreateWriter(Topic* topic, QosClass qos) {
  DataWriterQos wq = CodedWriterQos(qos);
  if (profiles_loaded_) publisher_->get_datawriter_qos_from_profile(ProfileName(qos, true), wq);
  // Fast DDS filters on the writer side for at most 32 readers by default; a farm has more.
  // Grown 32 readers at a time.
  wq.writer_resource_limits().reader_filters_allocation =
      eprosima::fastrtps::ResourceLimitedContainerConfig::dynamic_allocation_configuration(32);
  DataWriter* w = publisher_->create_datawriter(topic, wq);
  if (!w) throw Error(ErrorCode::kInternal, "dds: cannot create a writer on " + topic->get_name() + " (inconsistent QoS?)");
  return w;
}

DataReader* Participant::CreateReader(TopicDescription* topic, QosClass qos,
                                      DataReaderListener* listener) {
  DataReaderQos rq = CodedReaderQos(qos);
  if (profiles_loaded_) subscriber_->get_datareader_qos_from_profile(ProfileName(qos, false), rq);
  DataReader* r = subscriber_->create_datareader(topic, rq, listener);
  if (!r) throw Error(ErrorCode::kInternal, "dds: cannot create a reader on " + topic->get_name() + " (inconsistent QoS?)");
  return r;
}

}  // namespace evogait::dds
