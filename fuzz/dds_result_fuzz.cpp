// Fuzzes an evaluation result as the evolution service and the gateway receive it from a worker
// on the DDS domain: the bytes are the sample's CDR payload (encapsulation header included),
// deserialised as the readers do (dds::DeserializeSample), then read as they read it: a refusal
// (dds::ErrorFromResult), the indicators (dds::ResultFromMsg), the recorded trajectory
// (sim::TrajectoryFromJson, as crosschecks read it) and the robust conditions' JSON.
#include <cstddef>
#include <cstdint>

#include "evogait/common/error.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/sample.h"
#include "evogaitPubSubTypes.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace evogait;
  msg::EvaluationResult result;
  if (!dds::DeserializeSample<msg::EvaluationResultPubSubType>(data, size, result)) return 0;
  if (!result.ok()) (void)dds::ErrorFromResult(result);
  try {
    (void)dds::JobResultFromMsg(result);
  } catch (const Error&) {
  }
  return 0;
}
