#include "worker_app.h"

#include <unistd.h>

#include <chrono>

#include <spdlog/spdlog.h>

#include "evogait/common/error.h"
#include "evogait/common/worker_names.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/engines/run_job.h"
#include "evogait/sim/trial_json.h"
#include "evogaitPubSubTypes.h"

namespace evogait::simulator {
namespace {

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string HostName() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return host;
}

}  // namespace

struct WorkerApp::Dds {
  dds::Participant participant;
  dds::Writer<msg::EvaluationResult, msg::EvaluationResultPubSubType> results;
  dds::Writer<msg::WorkerStatus, msg::WorkerStatusPubSubType> status;
  std::unique_ptr<dds::Reader<msg::EvaluationRequest, msg::EvaluationRequestPubSubType>> requests;
  explicit Dds(const std::string& id)
      : participant("evogait-simulator " + id),
        results(participant, dds::topics::kEvaluationResult, dds::QosClass::kReliable),
        status(participant, dds::topics::kWorkerStatus, dds::QosClass::kState) {}
};

WorkerApp::WorkerApp(WorkerConfig config, std::shared_ptr<const sim::SimModel> model)
    : config_(std::move(config)), model_(std::move(model)) {
  if (config_.worker_id.empty()) config_.worker_id = HostName() + "-" + std::to_string(getpid());
  if (config_.worker_id == kCachedWorker)
    throw Error(ErrorCode::kInvalidArgument,
                std::string("worker id: \"") + kCachedWorker +
                    "\" is reserved (it marks evaluations copied, not simulated)");
  if (config_.threads < 1) config_.threads = 1;
  started_s_ = NowS();
  pool_ = std::make_unique<ThreadPool>(config_.threads);
  dds_ = std::make_unique<Dds>(config_.worker_id);
  dds_->requests =
      std::make_unique<dds::Reader<msg::EvaluationRequest, msg::EvaluationRequestPubSubType>>(
          dds_->participant,
          dds_->participant.WorkerTopicFor<msg::EvaluationRequestPubSubType>(
              dds::topics::kEvaluationRequest, config_.worker_id),
          dds::QosClass::kReliable,
          [this](const msg::EvaluationRequest& r, const eprosima::fastdds::dds::SampleInfo&) {
            // The filtered topic passes only this worker's requests (dds/worker_filter.h); a
            // second, cheap check.
            if (r.worker_id() != config_.worker_id) return;
            pool_->Submit([this, request = r] { RunRequest(&request); });
          });
}

WorkerApp::~WorkerApp() {
  Stop();
  dds_->requests.reset();  // no new requests...
  pool_.reset();           // ...and the trials running now finish and publish
}

void WorkerApp::Stop() {
  stop_ = true;
  cv_.notify_all();
}

void WorkerApp::Run() {
  spdlog::info("worker {}: {} threads, {}", config_.worker_id, config_.threads,
               dds_->participant.profiles_loaded() ? "XML QoS profiles" : "built-in QoS (no profile file)");
  while (!stop_) {
    PublishStatus();
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::duration<double>(config_.status_period_s), [this] { return stop_.load(); });
  }
  PublishStatus();
}

void WorkerApp::PublishStatus() {
  msg::WorkerStatus s;
  s.worker_id(config_.worker_id);
  s.host(HostName());
  s.capacity(config_.threads);
  s.busy(pool_->busy());
  s.completed(completed_.load());
  const double up = NowS() - started_s_;
  s.evaluations_per_s(up > 0 ? static_cast<double>(completed_.load()) / up : 0.0);
  s.protocol_version(dds::kProtocolVersion);
  dds_->status.Write(s);
}

void WorkerApp::RunRequest(const void* p) {
  const auto& req = *static_cast<const msg::EvaluationRequest*>(p);
  msg::EvaluationResult out;
  out.request_id(req.request_id());
  out.worker_id(config_.worker_id);
  const double start = NowS();
  try {
    dds::FillResult(engines::RunJob(*model_, dds::JobFromRequest(req)), out);
    out.ok(true);
    out.error_code(msg::ERROR_NONE);
  } catch (const Error& e) {
    out.ok(false);
    out.error_code(dds::ToMsg(e.code()));
    out.error(e.what());
  } catch (const std::exception& e) {
    out.ok(false);
    out.error_code(msg::ERROR_INTERNAL);
    out.error(e.what());
  }
  out.wall_time_s(NowS() - start);
  ++completed_;
  if (!out.ok()) spdlog::info("request {} refused: {}", req.request_id(), out.error());
  spdlog::debug("request {} done: experiment {} generation {} individual {}", req.request_id(),
                req.experiment_id(), req.generation(), req.individual());
  if (!dds_->results.Write(out)) spdlog::warn("could not publish the result of request {}", req.request_id());
}

}  // namespace evogait::simulator
