#include "evolution_app.h"

#include <chrono>
#include <deque>
#include <iostream>

#include "evogait/common/error.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/experiment/runner.h"
#include "evogaitPubSubTypes.h"

namespace evogait::evolution {
namespace {

struct Arrival {
  TaskKey task;
  experiment::EvaluationOutcome outcome;
  bool ok = true;
  std::string error;
};

}  // namespace

struct EvolutionApp::Dds {
  dds::Participant participant{"evogait-evolution"};
  dds::Writer<msg::EvaluationRequest, msg::EvaluationRequestPubSubType> requests{participant, dds::topics::kEvaluationRequest,
                                                                               dds::QosClass::kReliable};
  dds::Writer<msg::ExperimentProgress, msg::ExperimentProgressPubSubType> progress{
      participant, dds::topics::kExperimentProgress, dds::QosClass::kState};
  std::unique_ptr<dds::Reader<msg::EvaluationResult, msg::EvaluationResultPubSubType>> results;
  std::unique_ptr<dds::Reader<msg::WorkerStatus, msg::WorkerStatusPubSubType>> status;
  std::unique_ptr<dds::Reader<msg::ExperimentCommand, msg::ExperimentCommandPubSubType>> commands;
};

// One experiment in progress: its thread, and the results that arrived for it.
struct EvolutionApp::Run_ {
  std::int64_t id = 0;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<Arrival> inbox;
  std::atomic<bool> cancelled{false};
  std::atomic<bool> finished{false};
};

// Sends an experiment's trials through the shared dispatcher and hands back each result on the
// experiment's own thread (so its database connection is used by one thread only).
class EvolutionApp::RemoteEvaluator : public experiment::Evaluator {
 public:
  RemoteEvaluator(EvolutionApp& app, std::shared_ptr<Run_> run) : app_(app), run_(std::move(run)) {}
  void Evaluate(const std::vector<experiment::EvaluationJob>& jobs,
                const std::function<void(std::size_t, const experiment::EvaluationOutcome&)>& on_done) override {
    std::map<TaskKey, std::size_t> index;
    {
      std::lock_guard<std::mutex> lock(app_.mutex_);
      for (std::size_t i = 0; i < jobs.size(); ++i) {
        const TaskKey k{run_->id, jobs[i].generation, jobs[i].individual};
        index[k] = i;
        app_.jobs_[k] = jobs[i];
        app_.dispatcher_.Enqueue(k);
      }
    }
    app_.wake_.notify_all();
    auto drop = [&] {
      std::lock_guard<std::mutex> lock(app_.mutex_);
      app_.dispatcher_.DropExperiment(run_->id);
      for (const auto& [k, i] : index) app_.jobs_.erase(k);
    };
    try {
      std::size_t done = 0;
      while (done < jobs.size()) {
        Arrival a;
        {
          std::unique_lock<std::mutex> lock(run_->mutex);
          run_->cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return !run_->inbox.empty(); });
          if (run_->inbox.empty()) {
            if (app_.stop_ || run_->cancelled) throw Error(ErrorCode::kFailedPrecondition, "stopped");
            continue;
          }
          a = std::move(run_->inbox.front());
          run_->inbox.pop_front();
        }
        auto it = index.find(a.task);
        if (it == index.end()) continue;  // a result from an earlier, abandoned batch
        if (!a.ok) throw Error(ErrorCode::kInvalidArgument, "worker " + a.outcome.worker + " rejected a trial: " + a.error);
        {
          std::lock_guard<std::mutex> lock(app_.mutex_);
          app_.jobs_.erase(a.task);
        }
        on_done(it->second, a.outcome);
        ++done;
      }
    } catch (...) {
      drop();
      throw;
    }
    drop();
  }

 private:
  EvolutionApp& app_;
  std::shared_ptr<Run_> run_;
};

double EvolutionApp::Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

EvolutionApp::EvolutionApp(EvolutionConfig config) : config_(std::move(config)), dispatcher_(config_.dispatcher) {
  scan_store_ = store::Store::Open(config_.db_path);  // creates and migrates before anything else
  dds_ = std::make_unique<Dds>();
  dds_->results = std::make_unique<dds::Reader<msg::EvaluationResult, msg::EvaluationResultPubSubType>>(
      dds_->participant, dds::topics::kEvaluationResult, dds::QosClass::kReliable,
      [this](const msg::EvaluationResult& r, const eprosima::fastdds::dds::SampleInfo&) { OnResult(&r); });
  dds_->status = std::make_unique<dds::Reader<msg::WorkerStatus, msg::WorkerStatusPubSubType>>(
      dds_->participant, dds::topics::kWorkerStatus, dds::QosClass::kState,
      [this](const msg::WorkerStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
        if (s.protocol_version() != dds::kProtocolVersion) return;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          dispatcher_.WorkerSeen(s.worker_id(), s.capacity(), Now());
        }
        wake_.notify_all();
      });
  dds_->commands = std::make_unique<dds::Reader<msg::ExperimentCommand, msg::ExperimentCommandPubSubType>>(
      dds_->participant, dds::topics::kExperimentCommand, dds::QosClass::kCommand,
      [this](const msg::ExperimentCommand& c, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (c.command() == "cancelled") {
          auto it = runs_.find(c.experiment_id());
          if (it != runs_.end()) it->second->cancelled = true;
        }
        wake_.notify_all();
      });
}

EvolutionApp::~EvolutionApp() {
  Stop();
  std::map<std::int64_t, std::shared_ptr<Run_>> runs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    runs = runs_;
  }
  for (auto& [id, r] : runs)
    if (r->thread.joinable()) r->thread.join();
  dds_->results.reset();
  dds_->status.reset();
  dds_->commands.reset();
}

void EvolutionApp::Stop() {
  stop_ = true;
  wake_.notify_all();
}

void EvolutionApp::OnResult(const void* p) {
  const auto& r = *static_cast<const msg::EvaluationResult*>(p);
  std::shared_ptr<Run_> run;
  Arrival a;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto task = dispatcher_.Complete(r.request_id());
    if (!task) return;  // unknown, late or duplicate
    auto it = runs_.find(task->experiment_id);
    if (it == runs_.end()) return;
    run = it->second;
    a.task = *task;
  }
  a.ok = r.ok();
  a.error = r.error();
  a.outcome.result = dds::ResultFromMsg(r);
  a.outcome.wall_time_s = r.wall_time_s();
  a.outcome.worker = r.worker_id();
  a.outcome.conditions_json = r.conditions_json();
  {
    std::lock_guard<std::mutex> lock(run->mutex);
    run->inbox.push_back(std::move(a));
  }
  run->cv.notify_one();
  wake_.notify_all();
}

void EvolutionApp::StartExperiment(std::int64_t id) {
  auto run = std::make_shared<Run_>();
  run->id = id;
  runs_[id] = run;
  run->thread = std::thread([this, run] {
    try {
      auto store = store::Store::Open(config_.db_path);
      RemoteEvaluator evaluator(*this, run);
      experiment::RunHooks hooks;
      double last_check = 0, last_publish = 0;
      hooks.should_stop = [&] {
        if (stop_ || run->cancelled) return true;
        const double now = Now();
        if (now - last_check > config_.poll_period_s) {
          last_check = now;
          const auto row = store->GetExperiment(run->id);
          if (!row || row->status == "cancelled") run->cancelled = true;
        }
        return run->cancelled.load();
      };
      hooks.on_progress = [&](const experiment::Progress& p) {
        const double now = Now();
        if (now - last_publish < 0.5 && p.done < p.total) return;
        last_publish = now;
        msg::ExperimentProgress m;
        m.experiment_id(run->id);
        m.status("running");
        m.evaluations_done(p.done);
        m.evaluations_total(p.total);
        m.generation(p.generation);
        m.best_fitness(p.best_fitness);
        m.evaluations_per_s(p.evaluations_per_s);
        m.eta_s(p.eta_s);
        dds_->progress.Write(m);
      };
      std::cerr << "evogait-evolution: experiment " << run->id << " running\n";
      experiment::RunOutcome outcome;
      try {
        outcome = experiment::RunExperiment(*store, run->id, evaluator, hooks);
      } catch (const Error& e) {
        if (std::string(e.what()) != "stopped") throw;
        outcome = experiment::RunOutcome::kStopped;
      }
      const auto row = store->GetExperiment(run->id);
      std::cerr << "evogait-evolution: experiment " << run->id << " "
                << (outcome == experiment::RunOutcome::kCompleted ? "completed" : row ? row->status : "gone") << "\n";
      if (row) {
        msg::ExperimentProgress m;
        m.experiment_id(run->id);
        m.status(row->status);
        m.evaluations_done(row->evaluations_done);
        m.evaluations_total(row->evaluations_total);
        m.best_fitness(row->best_fitness.value_or(0.0));
        dds_->progress.Write(m);
      }
    } catch (const std::exception& e) {
      std::cerr << "evogait-evolution: experiment " << run->id << " failed: " << e.what() << "\n";
      try {
        auto store = store::Store::Open(config_.db_path);
        const auto row = store->GetExperiment(run->id);
        if (row && row->status != "cancelled" && row->status != "failed") store->SetStatus(run->id, "failed", e.what());
      } catch (const std::exception&) {
      }
    }
    run->finished = true;
    wake_.notify_all();
  });
}

void EvolutionApp::ScanDatabase() {
  std::vector<std::int64_t> ids;
  try {
    if (!scan_store_) scan_store_ = store::Store::Open(config_.db_path);
    ids = scan_store_->ExperimentsWithStatus({"queued", "running"});
  } catch (const std::exception& e) {
    std::cerr << "evogait-evolution: database scan failed: " << e.what() << "\n";
    scan_store_.reset();  // reopen on the next scan
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  // Reap finished runs.
  for (auto it = runs_.begin(); it != runs_.end();) {
    if (it->second->finished) {
      if (it->second->thread.joinable()) it->second->thread.join();
      it = runs_.erase(it);
    } else {
      ++it;
    }
  }
  if (stop_) return;
  for (auto id : ids)
    if (!runs_.count(id)) StartExperiment(id);
}

void EvolutionApp::Dispatch() {
  std::vector<std::pair<Assignment, experiment::EvaluationJob>> send;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = Now();
    for (const auto& w : dispatcher_.ExpireWorkers(now))
      std::cerr << "evogait-evolution: worker " << w << " is silent; its trials go to other workers\n";
    for (const auto& a : dispatcher_.Assign(now)) {
      auto j = jobs_.find(a.task);
      if (j != jobs_.end()) send.emplace_back(a, j->second);
    }
  }
  for (const auto& [a, job] : send) {
    msg::EvaluationRequest r;
    r.request_id(a.request_id);
    r.worker_id(a.worker_id);
    r.protocol_version(dds::kProtocolVersion);
    r.experiment_id(a.task.experiment_id);
    r.generation(a.task.generation);
    r.individual(a.task.individual);
    r.genes(dds::ToMsg(job.genome));
    r.trial_options_json(sim::ToJson(job.options).dump());
    r.record(false);
    if (job.robust.conditions > 0) r.robust_options_json(sim::ToJson(job.robust).dump());
    if (!dds_->requests.Write(r)) std::cerr << "evogait-evolution: could not send request " << a.request_id << "\n";
  }
}

void EvolutionApp::Run() {
  std::cerr << "evogait-evolution: database " << config_.db_path << ", "
            << (dds_->participant.profiles_loaded() ? "XML QoS profiles" : "built-in QoS (no profile file)") << "\n";
  double last_scan = 0;
  while (!stop_) {
    const double now = Now();
    if (now - last_scan >= config_.poll_period_s) {
      last_scan = now;
      ScanDatabase();
    }
    Dispatch();
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

}  // namespace evogait::evolution
