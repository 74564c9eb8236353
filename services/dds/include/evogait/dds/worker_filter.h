// A content filter that delivers an evaluation request only to the worker it is addressed to.
//
// Every simulator reads evogait/evaluation_request through a ContentFilteredTopic of this
// filter class, with its own worker id as the one parameter. A writer that knows the class
// (every evogait participant registers it) evaluates the filter for each matched reader and
// sends the sample to the addressed worker only, so a request costs one DATA message, not one
// per worker; Fast DDS sends the others a GAP. A writer that cannot filter (past its
// reader_filters_allocation, or another vendor) sends everything and each reader filters.
//
// The filter reads the first two members of the serialized EvaluationRequest (request_id,
// then worker_id, idl/evogait.idl) with the same CDR library as the generated code;
// tests/dds/worker_filter_test.cpp checks that against the generated serializer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace evogait::dds {

inline constexpr const char* kWorkerFilterClass = "EVOGAIT_WORKER_ID";
// The filter's expression. The filter ignores it (it has one job, and reads its one parameter),
// but a ContentFilteredTopic must have one.
inline constexpr const char* kWorkerFilterExpression = "worker_id = %0";
// The longest worker id: discovery carries a filter's parameters in at most 255 bytes (Fast
// DDS's string_255), and longer parameters break the match before that (with Fast DDS 2.9.1 on
// loopback, ids of 229 bytes reach their worker and ids of 233 do not). 200 keeps a margin;
// tests/dds/worker_filter_test.cpp sends a request to an id of this length.
inline constexpr std::size_t kMaxWorkerIdBytes = 200;

// How many times this process evaluated the worker filter, on either side (for tests: a
// writer that filters evaluates it for every matched worker and request).
std::uint64_t WorkerFilterEvaluations();

// The worker_id of a serialized EvaluationRequest (its CDR payload with the encapsulation
// header), or nothing when the payload is too short or malformed. A view into `data`: a writer
// evaluates the filter once per matched worker and request, so it allocates nothing.
std::optional<std::string_view> RequestWorkerId(const unsigned char* data, std::size_t length);

// Fast DDS's filter interfaces have no virtual destructor; no object is ever deleted through
// them (Fast DDS hands filters back to delete_content_filter), and the classes are final.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class WorkerFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  // The expression is ignored (there is only one filter of this class); the one parameter is
  // the worker id. Fails with RETCODE_BAD_PARAMETER for any other number of parameters.
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression, const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
  // The factory every participant registers (it has no state; filters own their worker id).
  static WorkerFilterFactory& Instance();
};
#pragma GCC diagnostic pop

}  // namespace evogait::dds
