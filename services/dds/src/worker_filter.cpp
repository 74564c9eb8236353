#include "evogait/dds/worker_filter.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <atomic>

namespace evogait::dds {
namespace {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastrtps::types::ReturnCode_t;

std::atomic<std::uint64_t> evaluations{0};

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"  // see WorkerFilterFactory
class WorkerFilter final : public IContentFilter {
 public:
  explicit WorkerFilter(std::string worker_id) : worker_id_(std::move(worker_id)) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override {
    evaluations.fetch_add(1, std::memory_order_relaxed);
    const auto id = RequestWorkerId(payload.data, payload.length);
    return id && *id == worker_id_;
  }
  void set_worker_id(std::string id) { worker_id_ = std::move(id); }

 private:
  std::string worker_id_;
};
#pragma GCC diagnostic pop

}  // namespace

std::uint64_t WorkerFilterEvaluations() {
  return evaluations.load(std::memory_order_relaxed);
}

std::optional<std::string> RequestWorkerId(const unsigned char* data, std::size_t length) {
  if (!data || length < 4) return std::nullopt;
  try {
    // FastBuffer does not write through a buffer it is only read from.
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<unsigned char*>(data)), length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    std::string request_id;
    std::string worker_id;
    cdr >> request_id >> worker_id;
    return worker_id;
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return std::nullopt;
  }
}

ReturnCode_t WorkerFilterFactory::create_content_filter(const char*, const char*,
                                                        const eprosima::fastdds::dds::TopicDataType*, const char*,
                                                        const ParameterSeq& filter_parameters,
                                                        IContentFilter*& filter_instance) {
  if (filter_parameters.length() != 1 || filter_parameters[0] == nullptr) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  if (filter_instance) {
    // An update of the parameters (the expression stays what it was).
    static_cast<WorkerFilter*>(filter_instance)->set_worker_id(filter_parameters[0]);
  } else {
    filter_instance = new WorkerFilter(filter_parameters[0]);
  }
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t WorkerFilterFactory::delete_content_filter(const char*, IContentFilter* filter_instance) {
  delete static_cast<WorkerFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

WorkerFilterFactory& WorkerFilterFactory::Instance() {
  static WorkerFilterFactory factory;
  return factory;
}

}  // namespace evogait::dds
