// Fuzzes an evaluation request as a simulator worker receives it from the DDS domain: the bytes
// are the sample's CDR payload (encapsulation header included). The worker filter
// (dds::RequestWorkerId) reads its worker id on the writer's side; the reader deserialises it
// (dds::DeserializeSample) and the worker converts it (dds::JobFromRequest) into trial
// options, genome and robust options. Where the generated deserialiser reads a request, the
// filter must read the same worker id, or requests would reach the wrong worker.
#include <cstddef>
#include <cstdint>
#include <string>

#include "evogait/common/error.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/sample.h"
#include "evogait/dds/worker_filter.h"
#include "evogaitPubSubTypes.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace evogait;
  const auto filtered = dds::RequestWorkerId(data, size);
  msg::EvaluationRequest request;
  if (!dds::DeserializeSample<msg::EvaluationRequestPubSubType>(data, size, request)) return 0;
  if (!filtered || *filtered != request.worker_id())
    fuzz::Fail("the worker filter reads \"" +
               (filtered ? std::string(*filtered) : std::string("nothing")) +
               "\" where the request names worker \"" + request.worker_id() + "\"");
  try {
    (void)dds::JobFromRequest(request);
  } catch (const Error&) {
  }
  return 0;
}
