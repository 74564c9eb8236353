#include "evogait/dds/worker_filter.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/wait.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/core/StackAllocatedSequence.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../test_domain.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogaitPubSubTypes.h"

namespace ed = evogait::dds;
namespace msg = evogait::msg;
using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

void UseLoopbackProfile() {
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE",
         (std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/config/dds/loopback.xml").c_str(), 1);
}

msg::EvaluationRequest Request(const std::string& request_id, const std::string& worker_id) {
  msg::EvaluationRequest r;
  r.request_id(request_id);
  r.worker_id(worker_id);
  r.protocol_version(ed::kProtocolVersion);
  r.experiment_id(12);
  r.generation(3);
  r.individual(4);
  evogait::sim::Job job;
  job.options.physics.body_mass_scale.assign(400, 1.0);  // longer than one CDR alignment block
  evogait::dds::FillRequest(job, r);
  return r;
}

SerializedPayload_t Serialize(const msg::EvaluationRequest& r) {
  msg::EvaluationRequestPubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<msg::EvaluationRequest*>(&r))());
  EXPECT_TRUE(type.serialize(const_cast<msg::EvaluationRequest*>(&r), &payload));
  return payload;
}

using Params = eprosima::fastdds::dds::StackAllocatedSequence<const char*, 4>;

IContentFilter* MakeFilter(const std::vector<const char*>& params, ReturnCode_t* rc) {
  Params seq;
  seq.length(static_cast<Params::size_type>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) seq[static_cast<Params::size_type>(i)] = params[i];
  IContentFilter* f = nullptr;
  *rc = ed::WorkerFilterFactory::Instance().create_content_filter(
      ed::kWorkerFilterClass, "t", nullptr, ed::kWorkerFilterExpression, seq, f);
  return f;
}

bool Passes(const IContentFilter& f, const SerializedPayload_t& p) {
  return f.evaluate(p, IContentFilter::FilterSampleInfo{}, eprosima::fastrtps::rtps::GUID_t{});
}

}  // namespace

TEST(WorkerFilter, ReadsTheWorkerIdThatTheGeneratedSerializerWrote) {
  for (const std::string& id : {std::string("farm-3"), std::string(""), std::string("host.example-123456"),
                                std::string(257, 'w')}) {
    const SerializedPayload_t p = Serialize(Request(std::string("12-3-4-").append(std::to_string(id.size())), id));
    const auto got = ed::RequestWorkerId(p.data, p.length);
    ASSERT_TRUE(got.has_value()) << id;
    EXPECT_EQ(*got, id);
  }
  // Every request id length modulo 4: the worker id's length is aligned after it.
  for (std::size_t n = 0; n <= 8; ++n) {
    const SerializedPayload_t p = Serialize(Request(std::string(n, 'r'), "farm-3"));
    const auto got = ed::RequestWorkerId(p.data, p.length);
    ASSERT_TRUE(got.has_value()) << n;
    EXPECT_EQ(*got, "farm-3") << n;
  }
}

TEST(WorkerFilter, RefusesAPayloadTooShortForItsStrings) {
  const SerializedPayload_t p = Serialize(Request("12-3-4-5", "farm-3"));
  EXPECT_FALSE(ed::RequestWorkerId(p.data, 0).has_value());
  EXPECT_FALSE(ed::RequestWorkerId(p.data, 3).has_value());
  EXPECT_FALSE(ed::RequestWorkerId(nullptr, 100).has_value());
  // Cut inside the worker id: 4 encapsulation bytes, 4 + 9 of "12-3-4-5\0", padding to 20, 4 of
  // the worker id's length, then only 2 of its 7 bytes.
  EXPECT_FALSE(ed::RequestWorkerId(p.data, 26).has_value());
  EXPECT_TRUE(ed::RequestWorkerId(p.data, 31).has_value());
  // Cut anywhere before the worker id's last byte (inside the request id, before its last byte,
  // inside the length): nothing. From there on: the id.
  for (std::uint32_t cut = 0; cut < p.length; ++cut) {
    const auto got = ed::RequestWorkerId(p.data, cut);
    if (cut < 31) {
      EXPECT_FALSE(got.has_value()) << cut;
    } else {
      ASSERT_TRUE(got.has_value()) << cut;
      EXPECT_EQ(*got, "farm-3") << cut;
    }
  }
}

// A big-endian payload (another vendor's or another machine's writer) is read as such.
TEST(WorkerFilter, ReadsABigEndianPayload) {
  const msg::EvaluationRequest r = Request("12-3-4-5", "farm-3");
  msg::EvaluationRequestPubSubType type;
  SerializedPayload_t p(type.getSerializedSizeProvider(const_cast<msg::EvaluationRequest*>(&r))());
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(p.data), p.max_size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::BIG_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  r.serialize(cdr);
  p.length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
  ASSERT_EQ(p.data[1], 0x00);  // CDR_BE
  const auto got = ed::RequestWorkerId(p.data, p.length);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, "farm-3");
}

TEST(WorkerFilter, PassesOnlyTheRequestsOfItsWorker) {
  ReturnCode_t rc;
  IContentFilter* f = MakeFilter({"farm-3"}, &rc);
  ASSERT_EQ(rc, ReturnCode_t::RETCODE_OK);
  ASSERT_NE(f, nullptr);
  EXPECT_TRUE(Passes(*f, Serialize(Request("1-0-0-0", "farm-3"))));
  EXPECT_FALSE(Passes(*f, Serialize(Request("1-0-0-1", "farm-30"))));
  EXPECT_FALSE(Passes(*f, Serialize(Request("1-0-0-2", "farm-"))));
  SerializedPayload_t garbage(8);
  garbage.length = 8;
  for (std::uint32_t i = 0; i < 8; ++i) garbage.data[i] = 0xff;
  EXPECT_FALSE(Passes(*f, garbage));

  // New parameters on the same filter (a reader whose worker id changed).
  Params seq;
  seq.length(1);
  seq[0] = "farm-30";
  EXPECT_EQ(ed::WorkerFilterFactory::Instance().create_content_filter(ed::kWorkerFilterClass, "t", nullptr,
                                                                       nullptr, seq, f),
            ReturnCode_t::RETCODE_OK);
  EXPECT_TRUE(Passes(*f, Serialize(Request("1-0-0-1", "farm-30"))));
  EXPECT_FALSE(Passes(*f, Serialize(Request("1-0-0-0", "farm-3"))));
  EXPECT_EQ(ed::WorkerFilterFactory::Instance().delete_content_filter(ed::kWorkerFilterClass, f),
            ReturnCode_t::RETCODE_OK);
}

TEST(WorkerFilter, NeedsExactlyOneParameter) {
  ReturnCode_t rc;
  EXPECT_EQ(MakeFilter({}, &rc), nullptr);
  EXPECT_EQ(rc, ReturnCode_t::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(MakeFilter({"a", "b"}, &rc), nullptr);
  EXPECT_EQ(rc, ReturnCode_t::RETCODE_BAD_PARAMETER);
}

// Real participants on the loopback profile: two workers' filtered readers and one writer. Each
// worker's reader is given every sample it receives, with no check of its own, so what it gets
// is what the filtered topic passed.
TEST(WorkerFilter, EachWorkerReaderGetsOnlyItsOwnRequests) {
  UseLoopbackProfile();
  const int domain = TestDomain();
  std::mutex mutex;
  std::condition_variable cv;
  std::map<std::string, std::vector<std::string>> got;  // worker id -> request ids received
  using RequestReader = ed::Reader<msg::EvaluationRequest, msg::EvaluationRequestPubSubType>;
  auto worker = [&](ed::Participant& p, const std::string& id) {
    return std::make_unique<RequestReader>(
        p, p.WorkerTopicFor<msg::EvaluationRequestPubSubType>(ed::topics::kEvaluationRequest, id),
        ed::QosClass::kReliable, [&, id](const msg::EvaluationRequest& r, const auto&) {
          std::lock_guard<std::mutex> lock(mutex);
          got[id].push_back(r.request_id());
          cv.notify_all();
        });
  };
  ed::Participant pa("worker-filter-test-a", domain);
  ed::Participant pb("worker-filter-test-b", domain);
  ed::Participant pw("worker-filter-test-writer", domain);
  ASSERT_TRUE(pw.profiles_loaded());
  auto a = worker(pa, "farm-a");
  auto b = worker(pb, "farm-b");
  // The same topic through the same worker filter is created once.
  EXPECT_EQ(pa.WorkerTopicFor<msg::EvaluationRequestPubSubType>(ed::topics::kEvaluationRequest, "farm-a"),
            pa.WorkerTopicFor<msg::EvaluationRequestPubSubType>(ed::topics::kEvaluationRequest, "farm-a"));
  ed::Writer<msg::EvaluationRequest, msg::EvaluationRequestPubSubType> writer(pw, ed::topics::kEvaluationRequest,
                                                                               ed::QosClass::kReliable);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (writer.MatchedReaders() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(writer.MatchedReaders(), 2);
  const std::vector<std::string> to = {"farm-a", "farm-b", "farm-b", "farm-c", "farm-a", "farm-b"};
  for (std::size_t i = 0; i < to.size(); ++i) ASSERT_TRUE(writer.Write(Request(std::string("r").append(std::to_string(i)), to[i])));
  ASSERT_TRUE(writer.WaitForAcknowledgments(10.0));
  std::unique_lock<std::mutex> lock(mutex);
  cv.wait_until(lock, deadline, [&] { return got["farm-a"].size() >= 2 && got["farm-b"].size() >= 3; });
  lock.unlock();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // anything more would arrive by now
  lock.lock();
  EXPECT_EQ(got["farm-a"], (std::vector<std::string>{"r0", "r4"}));
  EXPECT_EQ(got["farm-b"], (std::vector<std::string>{"r1", "r2", "r5"}));
}

// Across processes the writer filters: the writer's process evaluates the worker filter for each
// worker's reader and each request, and the readers still get only their own requests. (Within
// one process, as above, Fast DDS leaves the filtering to the readers.)
TEST(WorkerFilter, AWriterInAnotherProcessFiltersForEachWorker) {
  UseLoopbackProfile();
  const int domain = TestDomain();
  std::mutex mutex;
  std::map<std::string, std::vector<std::string>> got;
  using RequestReader = ed::Reader<msg::EvaluationRequest, msg::EvaluationRequestPubSubType>;
  std::vector<std::unique_ptr<ed::Participant>> participants;
  std::vector<std::unique_ptr<RequestReader>> readers;
  // The longest id discovery carries (kMaxWorkerIdBytes) reaches its worker too.
  const std::string longest(ed::kMaxWorkerIdBytes, 'L');
  for (const std::string& id : {std::string("remote-a"), std::string("remote-b"), longest}) {
    participants.push_back(std::make_unique<ed::Participant>("worker-filter-test-" + id, domain));
    ed::Participant& p = *participants.back();
    readers.push_back(std::make_unique<RequestReader>(
        p, p.WorkerTopicFor<msg::EvaluationRequestPubSubType>(ed::topics::kEvaluationRequest, id),
        ed::QosClass::kReliable, [&, id](const msg::EvaluationRequest& r, const auto&) {
          std::lock_guard<std::mutex> lock(mutex);
          got[id].push_back(r.request_id());
        }));
  }
  const std::string command = std::string("'")
                                  .append(WORKER_FILTER_WRITER)
                                  .append("' ")
                                  .append(std::to_string(domain))
                                  .append(" 3 remote-a remote-b remote-b remote-c ")
                                  .append(longest);
  FILE* out = popen(command.c_str(), "r");
  ASSERT_NE(out, nullptr);
  // The writer's last line is "evaluations=N" (Fast DDS may log lines of its own before it).
  unsigned long long evaluations = 0;
  int read = 0;
  char line[512];
  while (std::fgets(line, sizeof line, out))
    read = std::sscanf(line, "evaluations=%llu", &evaluations);
  const int status = pclose(out);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  ASSERT_EQ(read, 1);
  // Five requests, each evaluated for the three readers (more if a sample was sent again).
  EXPECT_GE(evaluations, 15u);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(got["remote-a"], (std::vector<std::string>{"remote-0"}));
  EXPECT_EQ(got["remote-b"], (std::vector<std::string>{"remote-1", "remote-2"}));
  EXPECT_EQ(got[longest], (std::vector<std::string>{"remote-4"}));
}
