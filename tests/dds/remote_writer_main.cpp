// A writer of evaluation requests in a process of its own, for worker_filter_test.cpp (requests
// within one process go by intra-process delivery, which Fast DDS never filters on the writer
// side).
//   worker_filter_writer DOMAIN READERS WORKER_ID...
// Waits until READERS readers are matched, writes one request to each WORKER_ID in turn, waits
// until every reader has acknowledged them, and prints how many times this process evaluated
// the worker filter as its last line, "evaluations=N". Exits 1 on a timeout.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "evogait/dds/participant.h"
#include "evogait/dds/worker_filter.h"
#include "evogaitPubSubTypes.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: worker_filter_writer DOMAIN READERS WORKER_ID...\n");
    return 2;
  }
  namespace ed = evogait::dds;
  ed::Participant p("worker-filter-test-remote-writer", std::atoi(argv[1]));
  ed::Writer<evogait::msg::EvaluationRequest, evogait::msg::EvaluationRequestPubSubType> writer(
      p, ed::topics::kEvaluationRequest, ed::QosClass::kReliable);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (writer.MatchedReaders() < std::atoi(argv[2])) {
    if (std::chrono::steady_clock::now() > deadline) return 1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (int i = 3; i < argc; ++i) {
    evogait::msg::EvaluationRequest r;
    r.request_id(std::string("remote-").append(std::to_string(i - 3)));
    r.worker_id(argv[i]);
    r.protocol_version(ed::kProtocolVersion);
    if (!writer.Write(r)) return 1;
  }
  if (!writer.WaitForAcknowledgments(10.0)) return 1;
  std::printf("evaluations=%llu\n", static_cast<unsigned long long>(ed::WorkerFilterEvaluations()));
  return 0;
}
