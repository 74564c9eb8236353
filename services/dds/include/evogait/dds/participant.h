// The DDS layer the services share: one DomainParticipant per process, typed writers and
// readers on evogait's topics with QoS from the XML profiles (config/dds/*.xml, selected with
// FASTRTPS_DEFAULT_PROFILES_FILE), and equivalent coded QoS when no profile file is loaded.
// Every Fast DDS call is checked; a failure throws Error(kInternal) naming what failed.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "evogait/common/error.h"
#include "evogait/dds/sample.h"
#include "evogait/dds/worker_filter.h"

namespace evogait::dds {

namespace topics {
inline constexpr const char* kEvaluationRequest = "evogait/evaluation_request";
inline constexpr const char* kEvaluationResult = "evogait/evaluation_result";
inline constexpr const char* kWorkerStatus = "evogait/worker_status";
inline constexpr const char* kExperimentCommand = "evogait/experiment_command";
inline constexpr const char* kExperimentProgress = "evogait/experiment_progress";
}  // namespace topics

// Endpoint QoS classes, each an XML profile "evogait.<class>.writer|reader".
// kRos2: ROS 2's default profile (RELIABLE, VOLATILE, KEEP_LAST 10), whose writers also match
// ROS 2's sensor-data readers (BEST_EFFORT); the live robot's topics use it.
enum class QosClass { kReliable, kState, kCommand, kRos2 };

// The DDS name of ROS 2 topic `ros_topic` ("/joint_states" -> "rt/joint_states").
inline std::string Ros2Topic(const std::string& ros_topic) {
  return std::string("rt/").append(ros_topic.size() > 0 && ros_topic[0] == '/' ? ros_topic.substr(1) : ros_topic);
}

// 6: the feedback model's four gains in GaitGenes and the sensors in TrialOptions;
// 5: every field typed: the options as the structs of idl/evogait_types.idl, the trajectory
// and the robust conditions as IDL structs (no JSON strings);
// 4: a recorded trajectory carries the targets the trial commanded (targets_rad);
// 3: trial options read with the servo's response time of 2 ms where they name none (a build
// of version 2 sends none for its one-step law, which a build of version 3 would read as 2 ms);
// 2: indicators as name/value pairs, error codes, enums.
inline constexpr unsigned kProtocolVersion = 6;

class Participant {
 public:
  // domain_id < 0: from EVOGAIT_DDS_DOMAIN, default 0.
  explicit Participant(const std::string& name, int domain_id = -1);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  // The topic `name` of the type `T` (its PubSubType `P`), created once. Its type support
  // refuses malformed samples (CheckedType, sample.h).
  template <typename P>
  eprosima::fastdds::dds::Topic* TopicFor(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    eprosima::fastdds::dds::TypeSupport type(new CheckedType<P>());
    if (type.register_type(participant_) != ReturnCodeOk())
      throw Error(ErrorCode::kInternal, "dds: cannot register type for " + name);
    auto* t = participant_->create_topic(name, type.get_type_name(), eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
    if (!t) throw Error(ErrorCode::kInternal, "dds: cannot create topic " + name);
    topics_[name] = t;
    return t;
  }
  // The topic `name` seen through the worker filter (worker_filter.h): only the samples
  // addressed to `worker_id` reach a reader on it. Created once per topic and worker. An id
  // longer than kMaxWorkerIdBytes is refused (kInvalidArgument).
  template <typename P>
  eprosima::fastdds::dds::TopicDescription* WorkerTopicFor(const std::string& name,
                                                           const std::string& worker_id) {
    // The id is the filter's parameter, which discovery carries: a longer one would never be
    // matched, and nothing would reach the reader.
    if (worker_id.size() > kMaxWorkerIdBytes)
      throw Error(ErrorCode::kInvalidArgument,
                  "worker id: at most " + std::to_string(kMaxWorkerIdBytes) + " bytes, not " +
                      std::to_string(worker_id.size()));
    eprosima::fastdds::dds::Topic* related = TopicFor<P>(name);
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string key = name + '\0' + worker_id;
    auto it = filtered_.find(key);
    if (it != filtered_.end()) return it->second;
    // Named by a counter, not by the worker id: discovery carries the name in 255 bytes too.
    const std::string filtered = name + "|worker-" + std::to_string(filtered_.size());
    auto* t = participant_->create_contentfilteredtopic(filtered, related, kWorkerFilterExpression,
                                                        {worker_id}, kWorkerFilterClass);
    if (!t) throw Error(ErrorCode::kInternal, "dds: cannot create the filtered topic " + filtered);
    filtered_[key] = t;
    return t;
  }
  // Every writer filters for any number of readers on the writer side (worker_filter.h).
  eprosima::fastdds::dds::DataWriter* CreateWriter(eprosima::fastdds::dds::Topic* topic, QosClass qos);
  eprosima::fastdds::dds::DataReader* CreateReader(
      eprosima::fastdds::dds::TopicDescription* topic, QosClass qos,
      eprosima::fastdds::dds::DataReaderListener* listener);
  // Whether the XML profiles were found (false: coded QoS and Fast DDS's default transports).
  bool profiles_loaded() const { return profiles_loaded_; }

 private:
  static eprosima::fastrtps::types::ReturnCode_t ReturnCodeOk();
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::ContentFilteredTopic*> filtered_;
  std::mutex mutex_;
  bool profiles_loaded_ = false;
};

// A typed writer.
template <typename T, typename P>
class Writer {
 public:
  Writer(Participant& p, const std::string& topic, QosClass qos) : writer_(p.CreateWriter(p.TopicFor<P>(topic), qos)) {}
  // Returns false if the sample could not be written (history full past max_blocking_time).
  bool Write(const T& sample) {
    std::lock_guard<std::mutex> lock(mutex_);
    return writer_->write(const_cast<T*>(&sample));
  }
  // Blocks until every matched reliable reader has acknowledged what was written (false on
  // timeout): a sample acknowledged is in the reader's history.
  bool WaitForAcknowledgments(double timeout_s) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  int MatchedReaders() const {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return s.current_count;
  }

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
  std::mutex mutex_;
};

// A typed reader that hands every valid sample to a callback, on Fast DDS's listener thread,
// and drops a malformed one (sample.h). Callbacks must be short (queue work elsewhere).
template <typename T, typename P>
class Reader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Callback = std::function<void(const T&, const eprosima::fastdds::dds::SampleInfo&)>;
  Reader(Participant& p, const std::string& topic, QosClass qos, Callback cb)
      : Reader(p, p.TopicFor<P>(topic), qos, std::move(cb)) {}
  // A reader on a filtered topic (Participant::WorkerTopicFor).
  Reader(Participant& p, eprosima::fastdds::dds::TopicDescription* topic, QosClass qos, Callback cb)
      : callback_(std::move(cb)), subscriber_(p.subscriber()) {
    reader_ = p.CreateReader(topic, qos, this);
  }
  // The DataReader goes first: its listener (this object) must not be called once destroyed.
  ~Reader() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    for (;;) {
      DeserializationFailed() = false;
      if (reader->take_next_sample(&sample, &info) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
      if (info.valid_data && !DeserializationFailed()) callback_(sample, info);
    }
  }
  int MatchedWriters() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return s.current_count;
  }

 private:
  Callback callback_;
  eprosima::fastdds::dds::Subscriber* subscriber_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace evogait::dds
