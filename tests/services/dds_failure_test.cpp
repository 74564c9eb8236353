// The DDS failure paths with real processes on loopback DDS: a worker refusing a request (bad
// genome, another protocol version) with its error code, a request id used twice, a worker
// that refuses everything, and a running experiment cancelled through the gateway.
#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <set>
#include <thread>
#include <map>
#include <mutex>

#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/indicator_table.h"
#include "evogait/sim/trial_json.h"
#include "evogait/store/store.h"
#include "evogaitPubSubTypes.h"
#include "service_process.h"

namespace {

namespace fs = std::filesystem;
namespace dds = evogait::dds;
namespace msg = evogait::msg;
namespace sim = evogait::sim;
namespace store = evogait::store;
namespace gait = evogait::gait;
namespace experiment = evogait::experiment;
using evogait::ErrorCode;
using evogait::HttpStatus;

// This process on the same loopback profile and private domain as the services it starts.
void JoinTestDomain() {
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE",
         (std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/config/dds/loopback.xml").c_str(), 1);
  setenv("EVOGAIT_DDS_DOMAIN", std::to_string(TestDomain()).c_str(), 1);
}

// A client of the simulator workers: sends requests, collects every result by request id.
class Client {
 public:
  Client()
      : participant_("evogait-test-client"),
        requests_(participant_, dds::topics::kEvaluationRequest, dds::QosClass::kReliable) {
    results_ =
        std::make_unique<dds::Reader<msg::EvaluationResult, msg::EvaluationResultPubSubType>>(
            participant_, dds::topics::kEvaluationResult, dds::QosClass::kReliable,
            [this](const msg::EvaluationResult& r, const eprosima::fastdds::dds::SampleInfo&) {
              std::lock_guard<std::mutex> lock(mutex_);
              results_by_id_[r.request_id()].push_back(r);
              cv_.notify_all();
            });
    status_ = std::make_unique<dds::Reader<msg::WorkerStatus, msg::WorkerStatusPubSubType>>(
        participant_, dds::topics::kWorkerStatus, dds::QosClass::kState,
        [this](const msg::WorkerStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          workers_.insert(s.worker_id());
          cv_.notify_all();
        });
  }
  ~Client() {
    results_.reset();
    status_.reset();
  }

  bool WaitForWorker(const std::string& id, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
      return workers_.count(id) > 0;
    }) && WaitMatched(timeout_s);
  }
  bool WaitMatched(double timeout_s) {
    return WaitFor([&] { return requests_.MatchedReaders() > 0 && results_->MatchedWriters() > 0; },
                   timeout_s);
  }

  msg::EvaluationRequest Request(const std::string& request_id, const std::string& worker,
                                 double duration_s = 0.5) {
    msg::EvaluationRequest r;
    r.request_id(request_id);
    r.worker_id(worker);
    r.protocol_version(dds::kProtocolVersion);
    sim::Job job;  // the neutral stance
    job.options.duration_s = duration_s;
    job.options.settle_s = 0.2;
    dds::FillRequest(job, r);
    return r;
  }
  void Send(const msg::EvaluationRequest& r) { ASSERT_TRUE(requests_.Write(r)); }
  // Waits until `n` results for `request_id` arrived (or the timeout); returns them all.
  std::vector<msg::EvaluationResult> Results(const std::string& request_id, std::size_t n,
                                             double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                 [&] { return results_by_id_[request_id].size() >= n; });
    return results_by_id_[request_id];
  }

 private:
  dds::Participant participant_;
  dds::Writer<msg::EvaluationRequest, msg::EvaluationRequestPubSubType> requests_;
  std::unique_ptr<dds::Reader<msg::EvaluationResult, msg::EvaluationResultPubSubType>> results_;
  std::unique_ptr<dds::Reader<msg::WorkerStatus, msg::WorkerStatusPubSubType>> status_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::string, std::vector<msg::EvaluationResult>> results_by_id_;
  std::set<std::string> workers_;
};

class DdsFailures : public ServiceTest {
 protected:
  DdsFailures() : ServiceTest("evogait-ddsfail") {}
  static void SetUpTestSuite() { JoinTestDomain(); }

  // Starts a gateway on a free port and returns the port it logged (0 if it did not start).
  int StartGateway(ServiceProcess& gateway, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"--db", db_, "--port", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    gateway.Start("evogait-gateway", args, Log("gateway"));
    return WaitForGatewayPort(Log("gateway"), 30);
  }
  // POST /evaluations of the neutral stance for `duration_s`; the status and the body.
  static std::pair<int, nlohmann::json> EvaluateOnce(int port, double duration_s) {
    httplib::Client http("127.0.0.1", port);
    http.set_read_timeout(300);
    const nlohmann::json body = {{"genome", gait::ToJson(gait::Genome{})},
                                 {"trial", {{"duration_s", duration_s}, {"settle_s", 0.2}}}};
    const auto r = http.Post("/api/v1/evaluations", body.dump(), "application/json");
    if (!r) return {-1, nullptr};
    return {r->status, nlohmann::json::parse(r->body, nullptr, false)};
  }
};

// The workers the gateway sees in GET /workers.
std::set<std::string> GatewayWorkers(int port) {
  httplib::Client http("127.0.0.1", port);
  const auto r = http.Get("/api/v1/workers");
  std::set<std::string> ids;
  if (!r || r->status != 200) return ids;
  const auto j = nlohmann::json::parse(r->body);  // kept: a range over a temporary's member dangles
  for (const auto& w : j["workers"]) ids.insert(w["worker_id"].get<std::string>());
  return ids;
}

// Whether the gateway's GET /workers shows `worker` running a trial (its busy heartbeat).
bool Busy(int port, const std::string& worker) {
  httplib::Client http("127.0.0.1", port);
  const auto r = http.Get("/api/v1/workers");
  if (!r || r->status != 200) return false;
  const auto j = nlohmann::json::parse(r->body);
  for (const auto& w : j["workers"])
    if (w["worker_id"] == worker && w["busy"].get<int>() > 0) return true;
  return false;
}

// The gateway's farm with no live worker answers POST /evaluations with 503 and Retry-After at
// once, not after its evaluation timeout.
TEST_F(DdsFailures, GatewayWithoutWorkersAnswers503) {
  ServiceProcess gateway;
  const int port = StartGateway(gateway, {"--evaluation-timeout", "600"});
  ASSERT_GT(port, 0) << ReadAll(Log("gateway"));
  httplib::Client http("127.0.0.1", port);
  http.set_read_timeout(60);  // far below the evaluation timeout: a wait for it fails here
  const nlohmann::json body = {{"genome", gait::ToJson(gait::Genome{})}, {"trial", {{"duration_s", 1}}}};
  const auto r = http.Post("/api/v1/evaluations", body.dump(), "application/json");
  ASSERT_TRUE(r) << "no answer within 60 s";
  EXPECT_EQ(r->status, 503) << r->body;
  EXPECT_NE(r->body.find("no live simulator workers"), std::string::npos) << r->body;
  EXPECT_EQ(r->get_header_value("Retry-After"), "1");
}

// A worker killed with SIGKILL while it runs the gateway's evaluation: the gateway sees it fall
// silent and sends the evaluation to the other worker, which answers; with no other worker
// left, the answer is a 503 naming the lost worker, well before the evaluation timeout.
TEST_F(DdsFailures, GatewayEvaluationSurvivesItsWorkerBeingKilled) {
  ServiceProcess gateway;
  const int port = StartGateway(gateway, {"--evaluation-timeout", "600"});
  ASSERT_GT(port, 0) << ReadAll(Log("gateway"));
  // Ids in this order: with equal loads the farm picks the first, the victim.
  ServiceProcess victim("evogait-simulator", {"--threads", "1", "--id", "a-victim", "--log-level", "debug"}, Log("victim"));
  ServiceProcess survivor("evogait-simulator", {"--threads", "1", "--id", "b-survivor"}, Log("survivor"));
  ASSERT_TRUE(WaitFor([&] { return GatewayWorkers(port).size() == 2; }, 60));
  std::pair<int, nlohmann::json> answer;
  std::thread client([&] { answer = EvaluateOnce(port, 60.0); });
  struct JoinAtExit {
    std::thread& t;
    ~JoinAtExit() {
      if (t.joinable()) t.join();
    }
  } join_client{client};
  // Killed once it has the request (the farm's pick is logged by nobody; the victim's busy
  // heartbeat shows it is running a trial).
  ASSERT_TRUE(WaitFor([&] { return Busy(port, "a-victim"); }, 60));
  victim.Kill();
  client.join();  // the answer must come: from the survivor
  ASSERT_EQ(answer.first, 200) << answer.second.dump();
  EXPECT_EQ(answer.second["worker"], "b-survivor");
  // Now the survivor alone, killed mid-evaluation: nobody is left.
  std::thread client2([&] { answer = EvaluateOnce(port, 60.0); });
  JoinAtExit join_client2{client2};
  ASSERT_TRUE(WaitFor([&] { return Busy(port, "b-survivor"); }, 60));
  survivor.Kill();
  client2.join();
  EXPECT_EQ(answer.first, 503) << answer.second.dump();
  EXPECT_NE(answer.second.dump().find("b-survivor stopped answering"), std::string::npos) << answer.second.dump();
}

// A worker of another protocol version (announced here with its heartbeat, and the least
// loaded) is never sent the gateway's evaluation: the real worker gets it.
TEST_F(DdsFailures, GatewaySkipsWorkersOfAnotherProtocolVersion) {
  ServiceProcess gateway;
  const int port = StartGateway(gateway);
  ASSERT_GT(port, 0) << ReadAll(Log("gateway"));
  ServiceProcess worker("evogait-simulator", {"--threads", "1", "--id", "z-current"}, Log("worker"));
  dds::Participant participant("evogait-test-old-worker");
  dds::Writer<msg::WorkerStatus, msg::WorkerStatusPubSubType> status(participant, dds::topics::kWorkerStatus,
                                                                    dds::QosClass::kState);
  // A request for the old worker would be seen here: this reader counts them.
  std::atomic<int> requests_for_old{0};
  dds::Reader<msg::EvaluationRequest, msg::EvaluationRequestPubSubType> requests(
      participant, dds::topics::kEvaluationRequest, dds::QosClass::kReliable,
      [&](const msg::EvaluationRequest& r, const eprosima::fastdds::dds::SampleInfo&) {
        if (r.worker_id() == "a-old") ++requests_for_old;
      });
  std::atomic<bool> beating{true};
  struct Join {
    std::atomic<bool>& flag;
    std::thread& t;
    ~Join() {
      flag = false;
      if (t.joinable()) t.join();
    }
  };
  std::thread heart;
  const Join join{beating, heart};
  heart = std::thread([&] {
    while (beating) {
      msg::WorkerStatus s;
      s.worker_id("a-old");
      s.host("test");
      s.capacity(64);
      s.busy(0);
      s.protocol_version(dds::kProtocolVersion + 1);
      status.Write(s);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  });
  ASSERT_TRUE(WaitFor([&] { return GatewayWorkers(port).count("z-current") > 0; }, 60));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the old worker's heartbeats arrive too
  for (int i = 0; i < 3; ++i) {
    const auto [code, body] = EvaluateOnce(port, 0.5);
    EXPECT_EQ(code, 200) << body.dump();
    EXPECT_EQ(body["worker"], "z-current");
  }
  beating = false;
  if (heart.joinable()) heart.join();
  EXPECT_EQ(requests_for_old.load(), 0);
}

// A genome the worker cannot run gets a refusal with the invalid-argument code and a message
// naming the gene, not silence; the worker keeps serving.
TEST_F(DdsFailures, WorkerRefusesABadGenomeWithItsCode) {
  ServiceProcess worker("evogait-simulator", {"--threads", "1", "--id", "refuser"}, Log("worker"));
  Client client;
  ASSERT_TRUE(client.WaitForWorker("refuser", 30));
  auto bad = client.Request("bad-genome", "refuser");
  auto genes = bad.genes();
  genes.frequency_hz(9.0);
  bad.genes(genes);
  client.Send(bad);
  const auto refused = client.Results("bad-genome", 1, 30);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_FALSE(refused[0].ok());
  EXPECT_EQ(refused[0].error_code(), msg::ERROR_INVALID_ARGUMENT);
  EXPECT_NE(refused[0].error().find("frequency_hz"), std::string::npos) << refused[0].error();
  EXPECT_EQ(dds::ErrorFromResult(refused[0]).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(HttpStatus(dds::ErrorFromResult(refused[0]).code()), 400);

  client.Send(client.Request("good", "refuser"));
  const auto good = client.Results("good", 1, 60);
  ASSERT_EQ(good.size(), 1u);
  EXPECT_TRUE(good[0].ok()) << good[0].error();
  EXPECT_EQ(good[0].indicators().size(), sim::kIndicators.size());
}

// A request of another protocol version is refused with ERROR_UNSUPPORTED_VERSION.
TEST_F(DdsFailures, ProtocolMismatchIsRefused) {
  ServiceProcess worker("evogait-simulator", {"--threads", "1", "--id", "versioned"},
                        Log("worker"));
  Client client;
  ASSERT_TRUE(client.WaitForWorker("versioned", 30));
  auto old = client.Request("old-client", "versioned");
  old.protocol_version(dds::kProtocolVersion - 1);
  client.Send(old);
  const auto r = client.Results("old-client", 1, 30);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].ok());
  EXPECT_EQ(r[0].error_code(), msg::ERROR_UNSUPPORTED_VERSION);
  EXPECT_NE(r[0].error().find("protocol_version"), std::string::npos) << r[0].error();
  EXPECT_EQ(HttpStatus(dds::FromMsg(r[0].error_code())), 502);
}

// A client that reuses a request id within seconds gets a result for each request, never
// silence: the result topic keeps several samples per request id.
TEST_F(DdsFailures, ReusedRequestIdGetsEveryResult) {
  ServiceProcess worker("evogait-simulator", {"--threads", "2", "--id", "reused"}, Log("worker"));
  Client client;
  ASSERT_TRUE(client.WaitForWorker("reused", 30));
  const auto request = client.Request("same-id", "reused", 0.2);
  client.Send(request);
  ASSERT_EQ(client.Results("same-id", 1, 60).size(), 1u);
  client.Send(request);  // again, right after the first result
  client.Send(request);  // and a third time while the second may still run
  const auto all = client.Results("same-id", 3, 60);
  ASSERT_EQ(all.size(), 3u) << "a reused request id went unanswered";
  for (const auto& r : all) {
    EXPECT_TRUE(r.ok()) << r.error();
    // Deterministic: every answer carries the same indicators.
    EXPECT_EQ(dds::ResultFromMsg(r).indicators.distance_m,
              dds::ResultFromMsg(all[0]).indicators.distance_m);
  }
  EXPECT_EQ(ReadAll(Log("worker")).find("could not publish"), std::string::npos)
      << ReadAll(Log("worker"));
}

// A worker that refuses every trial: the evolution service marks the experiment failed with the
// worker's own message (it does not hang, and does not retry for ever).
TEST_F(DdsFailures, ExperimentFailsWithTheWorkersRefusal) {
  experiment::ExperimentConfig c;
  c.name = "refused";
  c.population_size = 4;
  c.generations = 1;
  c.trial.duration_s = 0.5;
  experiment::Validate(c);
  std::int64_t id = 0;
  {
    auto s = store::Store::Open(db_);
    id = s->CreateExperiment(c.name, c.algorithm, experiment::ToJson(c).dump(), 0, 4);
  }
  // The refusing worker: this test process, announcing itself and answering ok = false.
  dds::Participant p("evogait-test-refusing-worker");
  dds::Writer<msg::WorkerStatus, msg::WorkerStatusPubSubType> status(p, dds::topics::kWorkerStatus,
                                                                     dds::QosClass::kState);
  dds::Writer<msg::EvaluationResult, msg::EvaluationResultPubSubType> results(
      p, dds::topics::kEvaluationResult, dds::QosClass::kReliable);
  std::mutex mutex;
  std::vector<msg::EvaluationRequest> pending;
  dds::Reader<msg::EvaluationRequest, msg::EvaluationRequestPubSubType> requests(
      p, dds::topics::kEvaluationRequest, dds::QosClass::kReliable,
      [&](const msg::EvaluationRequest& r, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        pending.push_back(r);
      });
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2"}, Log("evolution"));
  auto status_of = [&] { return store::Store::Open(db_)->GetExperiment(id)->status; };
  const bool failed = WaitFor(
      [&] {
        msg::WorkerStatus st;
        st.worker_id("no-thanks");
        st.host("test");
        st.capacity(1);
        st.protocol_version(dds::kProtocolVersion);
        status.Write(st);
        std::vector<msg::EvaluationRequest> todo;
        {
          std::lock_guard<std::mutex> lock(mutex);
          todo.swap(pending);
        }
        for (const auto& r : todo) {
          msg::EvaluationResult out;
          out.request_id(r.request_id());
          out.worker_id("no-thanks");
          out.ok(false);
          out.error_code(msg::ERROR_INVALID_ARGUMENT);
          out.error("trial.physics: this worker refuses everything");
          results.Write(out);
        }
        return status_of() == store::ExperimentStatus::kFailed;
      },
      60);
  ASSERT_TRUE(failed) << store::ToString(status_of());
  const auto row = store::Store::Open(db_)->GetExperiment(id);
  EXPECT_NE(row->error.find("this worker refuses everything"), std::string::npos)
      << row->error << "\n"
      << ReadAll(Log("evolution"));
  EXPECT_NE(row->error.find("no-thanks"), std::string::npos) << row->error;
  EXPECT_EQ(row->evaluations_done, 0);
}

// A running experiment cancelled through the gateway stays cancelled: the evolution service
// stops it, stores nothing more, and never marks it completed.
TEST_F(DdsFailures, CancellingARunningExperimentThroughTheServices) {
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2"}, Log("evolution"));
  ServiceProcess worker("evogait-simulator", {"--threads", "1", "--id", "canceller"},
                        Log("worker"));
  ServiceProcess gateway("evogait-gateway", {"--db", db_, "--port", "0"}, Log("gateway"));
  const int port = WaitForGatewayPort(Log("gateway"), 30);
  ASSERT_GT(port, 0) << "the gateway logged no port";
  httplib::Client http("127.0.0.1", port);
  const nlohmann::json config = {{"name", "to-cancel"},
                                 {"population_size", 4},
                                 {"generations", 50},
                                 {"initial", "stance"},
                                 {"trial", {{"duration_s", 1}}}};
  const auto submitted = http.Post("/api/v1/experiments", config.dump(), "application/json");
  ASSERT_TRUE(submitted);
  ASSERT_EQ(submitted->status, 201) << submitted->body;
  const auto id = nlohmann::json::parse(submitted->body)["id"].get<std::int64_t>();
  auto row = [&] { return *store::Store::Open(db_)->GetExperiment(id); };
  ASSERT_TRUE(WaitFor([&] { return row().evaluations_done >= 2; }, 120))
      << store::ToString(row().status);
  const auto cancel = http.Post("/api/v1/experiments/" + std::to_string(id) + "/cancel");
  ASSERT_TRUE(cancel);
  ASSERT_EQ(cancel->status, 200) << cancel->body;
  EXPECT_EQ(nlohmann::json::parse(cancel->body)["status"], "cancelled");
  // The evolution service notices, stops the run and logs it.
  ASSERT_TRUE(WaitFor(
      [&] {
        return ReadAll(Log("evolution")).find("experiment " + std::to_string(id) + " cancelled") !=
               std::string::npos;
      },
      30))
      << ReadAll(Log("evolution"));
  const long long stored = row().evaluations_done;
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_EQ(row().status, store::ExperimentStatus::kCancelled);
  EXPECT_LE(row().evaluations_done, stored + 1);  // at most one trial that was already running
  EXPECT_LT(row().evaluations_done, 200);
  const auto again = http.Post("/api/v1/experiments/" + std::to_string(id) + "/cancel");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 409);
}

}  // namespace
