// Writes the seed corpus of the DDS targets (fuzz/corpus/dds_request_fuzz,
// fuzz/corpus/dds_result_fuzz): real requests and results, serialised by the generated type support
// as a writer sends them.
//   evogait_fuzz_dds_seeds CORPUS_DIR
#include <cstdio>
#include <fstream>
#include <string>

#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/conditions.h"
#include "evogait/sim/options.h"
#include "evogaitPubSubTypes.h"

namespace {

using namespace evogait;

template <typename P, typename T>
void Write(const std::string& path, T sample) {
  P type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload))
    throw Error(ErrorCode::kInternal, "cannot serialise " + path);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(payload.data), payload.length);
}

gait::Genome Walking() {
  gait::Genome g;
  g.frequency_hz = 0.8;
  g.hip_pitch_amplitude_deg = 6.0;
  g.knee_pitch_amplitude_deg = 4.0;
  g.knee_pitch_phase_rad = -1.5707963267948966;
  g.ankle_pitch_amplitude_deg = 7.2;
  g.ankle_pitch_phase_rad = 2.55;
  g.swing_amplitude = 50.0;
  return g;
}

msg::EvaluationRequest Request(const std::string& worker, sim::Job job = {}) {
  msg::EvaluationRequest r;
  r.request_id("gateway-4242-7");
  r.worker_id(worker);
  r.protocol_version(evogait::dds::kProtocolVersion);
  job.genome = Walking();
  evogait::dds::FillRequest(job, r);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  using RequestType = msg::EvaluationRequestPubSubType;
  using ResultType = msg::EvaluationResultPubSubType;

  Write<RequestType>(dir + "/dds_request_fuzz/gateway-request", Request("host-1234"));
  sim::Job robust_job;
  robust_job.robust.conditions = 4;
  auto robust = Request("a-worker-with-a-long-name-0123456789", robust_job);
  robust.request_id("evolution-3-g12-i4-a1");
  robust.experiment_id(3);
  robust.generation(12);
  robust.individual(4);
  Write<RequestType>(dir + "/dds_request_fuzz/robust-request", robust);
  sim::Job recorded_job;
  recorded_job.options.duration_s = 2;
  recorded_job.options.engine = sim::EngineKind::kMujoco;
  recorded_job.record = true;
  auto recorded = Request("w", recorded_job);
  Write<RequestType>(dir + "/dds_request_fuzz/recorded-request", recorded);
  auto old = Request("host-1234");
  old.protocol_version(4);
  Write<RequestType>(dir + "/dds_request_fuzz/old-protocol-request", old);

  msg::EvaluationResult ok;
  ok.request_id("gateway-4242-7");
  ok.worker_id("host-1234");
  ok.ok(true);
  sim::JobResult r;
  r.result.fitness = 0.25;
  r.result.indicators.distance_m = 1.5;
  evogait::dds::FillResult(r, ok);
  ok.wall_time_s(1.25);
  Write<ResultType>(dir + "/dds_result_fuzz/ok-result", ok);
  auto traced = ok;
  sim::Trajectory t;
  t.rate_hz = 50;
  t.gait_start_s = 1;
  sim::TrajectoryFrame f{};
  f.position_m[2] = 0.3;
  f.orientation_wxyz[0] = 1;
  t.frames = {f, f};
  r.trajectory = t;
  r.conditions = {sim::Condition{}};
  r.condition_results = {r.result};
  evogait::dds::FillResult(r, traced);
  Write<ResultType>(dir + "/dds_result_fuzz/recorded-result", traced);
  msg::EvaluationResult refused;
  refused.request_id("evolution-3-g12-i4-a1");
  refused.worker_id("host-1234");
  refused.ok(false);
  refused.error_code(msg::ERROR_INVALID_ARGUMENT);
  refused.error("trial.duration_s: 700 is outside [0.01, 600]");
  Write<ResultType>(dir + "/dds_result_fuzz/refused-result", refused);
  return 0;
}
