#include "evogait/dds/remote_farm.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogaitPubSubTypes.h"

namespace evogait::dds {
namespace {

double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Arrival {
  int individual = 0;  // the job's index in its call
  experiment::EvaluationOutcome outcome;
  std::optional<Error> refusal;  // the worker's error, or why its result could not be read
};

// One Evaluate call: its jobs, and the results that arrived for it.
struct Call {
  std::vector<experiment::EvaluationJob> jobs;
  std::deque<Arrival> inbox;
  std::condition_variable cv;
};

struct Heard {
  msg::WorkerStatus status;
  double seen_s = 0;
};

}  // namespace

struct RemoteFarm::Impl {
  Participant& participant;
  Writer<msg::EvaluationRequest, msg::EvaluationRequestPubSubType> requests;
  std::unique_ptr<Reader<msg::EvaluationResult, msg::EvaluationResultPubSubType>> results;
  std::unique_ptr<Reader<msg::WorkerStatus, msg::WorkerStatusPubSubType>> status;
  DispatcherOptions options;

  std::mutex mutex;  // guards everything below
  std::condition_variable wake;
  Dispatcher dispatcher;
  std::map<std::int64_t, Call*> calls;        // by the dispatcher's group (its "experiment")
  std::map<std::string, Heard> workers;       // every worker heard from, any version
  std::map<std::string, double> expired;      // worker -> when it was declared dead
  std::int64_t next_group = 1;
  bool stop = false;
  std::thread thread;

  Impl(Participant& p, DispatcherOptions o)
      : participant(p), requests(p, topics::kEvaluationRequest, QosClass::kReliable), options(o), dispatcher(o) {}

  void OnStatus(const msg::WorkerStatus& s) {
    std::lock_guard<std::mutex> lock(mutex);
    workers[s.worker_id()] = {s, Now()};
    if (s.protocol_version() != kProtocolVersion) return;
    if (dispatcher.WorkerSeen(s.worker_id(), s.capacity(), Now(), s.busy())) {
      expired.erase(s.worker_id());
      spdlog::info("worker {} joined, capacity {} ({} live)", s.worker_id(), s.capacity(), dispatcher.live_workers());
    }
    wake.notify_all();
  }

  void OnResult(const msg::EvaluationResult& r) {
    Arrival a;
    std::lock_guard<std::mutex> lock(mutex);
    const auto task = dispatcher.Complete(r.request_id());
    if (!task) return;  // not ours, late or a duplicate
    dispatcher.TrialTime(r.wall_time_s());
    const auto call = calls.find(task->experiment_id);
    if (call == calls.end()) return;  // its call has ended
    a.individual = task->individual;
    if (!r.ok()) {
      a.refusal = ErrorFromResult(r);
    } else {
      try {
        static_cast<sim::JobResult&>(a.outcome) = JobResultFromMsg(r);
      } catch (const Error& e) {
        a.refusal = e;
      }
    }
    a.outcome.wall_time_s = r.wall_time_s();
    a.outcome.worker = r.worker_id();
    call->second->inbox.push_back(std::move(a));
    call->second->cv.notify_all();
    wake.notify_all();
  }

  // Expires silent workers and sends what the dispatcher assigns, until stopped.
  void Loop() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stop) {
      const double now = Now();
      for (const auto& w : dispatcher.ExpireWorkers(now)) {
        expired[w] = now;
        spdlog::warn("worker {} is silent; its trials go to other workers", w);
      }
      std::vector<msg::EvaluationRequest> send;
      for (const auto& a : dispatcher.Assign(now)) {
        const auto call = calls.find(a.task.experiment_id);
        if (call == calls.end()) continue;
        const auto& job = call->second->jobs[static_cast<std::size_t>(a.task.individual)];
        msg::EvaluationRequest r;
        r.request_id(a.request_id);
        r.worker_id(a.worker_id);
        r.protocol_version(kProtocolVersion);
        r.experiment_id(job.experiment_id);
        r.generation(job.generation);
        r.individual(job.individual);
        FillRequest(job, r);
        send.push_back(std::move(r));
      }
      if (!send.empty()) {
        lock.unlock();
        for (const auto& r : send)
          if (!requests.Write(r)) spdlog::warn("could not send request {}", r.request_id());
        lock.lock();
        continue;  // assign again at once: a result may have freed a slot meanwhile
      }
      wake.wait_for(lock, std::chrono::milliseconds(50));
    }
  }
};

RemoteFarm::RemoteFarm(Participant& participant, DispatcherOptions options)
    : impl_(std::make_unique<Impl>(participant, options)) {
  auto* im = impl_.get();
  im->status = std::make_unique<Reader<msg::WorkerStatus, msg::WorkerStatusPubSubType>>(
      participant, topics::kWorkerStatus, QosClass::kState,
      [im](const msg::WorkerStatus& s, const eprosima::fastdds::dds::SampleInfo&) { im->OnStatus(s); });
  im->results = std::make_unique<Reader<msg::EvaluationResult, msg::EvaluationResultPubSubType>>(
      participant, topics::kEvaluationResult, QosClass::kReliable,
      [im](const msg::EvaluationResult& r, const eprosima::fastdds::dds::SampleInfo&) { im->OnResult(r); });
  im->thread = std::thread([im] { im->Loop(); });
}

RemoteFarm::~RemoteFarm() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->wake.notify_all();
  impl_->thread.join();
  impl_->results.reset();
  impl_->status.reset();
}

std::vector<experiment::WorkerInfo> RemoteFarm::Workers() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<experiment::WorkerInfo> out;
  const double now = Now();
  for (const auto& [id, heard] : impl_->workers) {
    if (now - heard.seen_s > impl_->options.worker_timeout_s) continue;
    experiment::WorkerInfo w;
    w.worker_id = id;
    w.host = heard.status.host();
    w.capacity = heard.status.capacity();
    w.busy = heard.status.busy();
    w.completed = static_cast<long long>(heard.status.completed());
    w.evaluations_per_s = heard.status.evaluations_per_s();
    w.last_seen_s_ago = now - heard.seen_s;
    out.push_back(w);
  }
  return out;
}

std::size_t RemoteFarm::live_workers() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->dispatcher.live_workers();
}

void RemoteFarm::Evaluate(const std::vector<experiment::EvaluationJob>& jobs,
                          const std::function<void(std::size_t, const experiment::EvaluationOutcome&)>& on_done,
                          const CallLimits& limits) {
  if (jobs.empty()) return;
  auto* im = impl_.get();
  Call call;
  call.jobs = jobs;
  const double started = Now();
  std::int64_t group = 0;
  {
    std::lock_guard<std::mutex> lock(im->mutex);
    group = im->next_group++;
    im->calls[group] = &call;
    // The dispatcher's task: this call's group and the job's index in it.
    for (std::size_t i = 0; i < jobs.size(); ++i)
      im->dispatcher.Enqueue(TaskKey{group, jobs[i].generation, static_cast<int>(i)});
  }
  im->wake.notify_all();
  auto end = [&] {
    std::lock_guard<std::mutex> lock(im->mutex);
    im->dispatcher.DropExperiment(group);
    im->calls.erase(group);
  };
  try {
    std::vector<bool> done(jobs.size(), false);
    std::size_t left = jobs.size();
    while (left > 0) {
      std::optional<Arrival> a;
      {
        std::unique_lock<std::mutex> lock(im->mutex);
        call.cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return !call.inbox.empty(); });
        if (!call.inbox.empty()) {
          a = std::move(call.inbox.front());
          call.inbox.pop_front();
        } else if (limits.need_workers && im->dispatcher.live_workers() == 0) {
          std::string lost;
          for (const auto& [w, when] : im->expired)
            if (when >= started) lost = w;
          if (lost.empty()) throw Error(ErrorCode::kUnavailable, "no live simulator workers");
          throw Error(ErrorCode::kUnavailable, "worker " + lost +
                                                   " stopped answering during the evaluation, and no other "
                                                   "simulator worker is live");
        }
      }
      if (!a) {
        if (limits.stop && limits.stop()) throw EvaluationStopped{};
        if (limits.timeout_s > 0 && Now() - started > limits.timeout_s)
          throw Error(ErrorCode::kDeadlineExceeded, "no result within " + FormatNumber(limits.timeout_s) + " s");
        continue;
      }
      if (a->refusal) throw *a->refusal;
      const auto i = static_cast<std::size_t>(a->individual);
      if (done[i]) continue;
      done[i] = true;
      --left;
      on_done(i, a->outcome);
    }
  } catch (...) {
    end();
    throw;
  }
  end();
}

}  // namespace evogait::dds
