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
    const auto id = RequestWorkerId(payload.data, payload.length);  // a view: no allocation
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

std::optional<std::string_view> RequestWorkerId(const unsigned char* data, std::size_t length) {
  if (!data || length < 4) return std::nullopt;
  try {
    // FastBuffer does not write through a buffer it is only read from.
    char* begin = reinterpret_cast<char*>(const_cast<unsigned char*>(data));
    eprosima::fastcdr::FastBuffer buffer(begin, length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    // A CDR string is its length (the terminating NUL included), aligned to 4, then its bytes.
    std::uint32_t bytes = 0;
    cdr >> bytes;  // request_id, skipped
    if (bytes > 0) {
      if (!cdr.jump(bytes - 1)) return std::nullopt;
      // Its last byte is read, not skipped: Fast CDR aligns a number only after data narrower
      // than it, and a jump does not count as data.
      char last = 0;
      cdr >> last;
    }
    cdr >> bytes;  // worker_id, read where it lies
    const char* first = cdr.getCurrentPosition();
    if (bytes > static_cast<std::size_t>(begin + length - first)) return std::nullopt;
    std::size_t chars = bytes;
    if (chars > 0 && first[chars - 1] == '\0') --chars;  // as the generated code reads it
    return std::string_view(first, chars);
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
