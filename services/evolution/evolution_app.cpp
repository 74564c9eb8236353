#include "evolution_app.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <optional>
#include <random>

#include <spdlog/spdlog.h>

#include "evogait/common/error.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/dds/remote_farm.h"
#include "evogait/experiment/runner.h"
#include "evogaitPubSubTypes.h"

namespace evogait::evolution {
namespace {

msg::ExperimentStatus ToMsg(store::ExperimentStatus s) {
  switch (s) {
    case store::ExperimentStatus::kQueued:
      return msg::STATUS_QUEUED;
    case store::ExperimentStatus::kRunning:
      return msg::STATUS_RUNNING;
    case store::ExperimentStatus::kCompleted:
      return msg::STATUS_COMPLETED;
    case store::ExperimentStatus::kCancelled:
      return msg::STATUS_CANCELLED;
    case store::ExperimentStatus::kFailed:
      return msg::STATUS_FAILED;
  }
  return msg::STATUS_FAILED;
}

}  // namespace

struct EvolutionApp::Dds {
  dds::Participant participant{"evogait-evolution"};
  dds::Writer<msg::ExperimentProgress, msg::ExperimentProgressPubSubType> progress{
      participant, dds::topics::kExperimentProgress, dds::QosClass::kState};
  dds::RemoteFarm farm;
  std::unique_ptr<dds::Reader<msg::ExperimentCommand, msg::ExperimentCommandPubSubType>> commands;
  explicit Dds(const dds::DispatcherOptions& o) : farm(participant, o) {}
};

// One experiment in progress: its thread and its state.
struct EvolutionApp::Run_ {
  std::int64_t id = 0;
  std::thread thread;
  std::atomic<bool> cancelled{false};
  std::atomic<bool> lease_lost{false};  // another service holds it now: stop without a word
  std::atomic<bool> finished{false};
  std::atomic<bool> errored{false};  // ended with an error (not a stop, a cancel or the end)
  double lease_renewed = 0;  // Now() of the last successful renewal (main loop only)
};

double EvolutionApp::Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {
std::string DefaultOwner() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) std::snprintf(host, sizeof(host), "unknown");
  std::random_device rd;
  char suffix[17];
  std::snprintf(suffix, sizeof(suffix), "%08x%08x", rd(), rd());
  return std::string(host) + ":" + std::to_string(getpid()) + ":" + suffix;
}
}  // namespace

EvolutionApp::EvolutionApp(EvolutionConfig config) : config_(std::move(config)) {
  if (!(config_.lease_s >= 1 && config_.lease_s <= 3600))
    ThrowInvalid("lease: must be in [1, 3600] s");
  if (config_.owner.empty()) config_.owner = DefaultOwner();
  scan_store_ = store::Store::Open(config_.db_path);  // creates and migrates before anything else
  dds_ = std::make_unique<Dds>(config_.dispatcher);
  dds_->commands =
      std::make_unique<dds::Reader<msg::ExperimentCommand, msg::ExperimentCommandPubSubType>>(
          dds_->participant, dds::topics::kExperimentCommand, dds::QosClass::kCommand,
          [this](const msg::ExperimentCommand& c, const eprosima::fastdds::dds::SampleInfo&) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (c.command() == msg::COMMAND_CANCELLED) {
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
  dds_->commands.reset();
}

void EvolutionApp::Stop() {
  stop_ = true;
  wake_.notify_all();
}

void EvolutionApp::StartExperiment(std::int64_t id) {
  auto run = std::make_shared<Run_>();
  run->id = id;
  runs_[id] = run;
  run->thread = std::thread([this, run] {
    try {
      auto store = store::Store::Open(config_.db_path);
      // The experiment's trials through the shared scheduler, waiting for workers while none is
      // live; results are handed back on this thread, so its connection has one user.
      dds::RemoteEvaluator evaluator(
          dds_->farm, dds::CallLimits{0.0, false, [this, run] { return stop_ || run->cancelled || run->lease_lost; }});
      experiment::RunHooks hooks;
      double last_check = 0, last_publish = 0;
      hooks.should_stop = [&] {
        if (stop_ || run->cancelled || run->lease_lost) return true;
        const double now = Now();
        if (now - last_check > config_.poll_period_s) {
          last_check = now;
          const auto row = store->GetExperiment(run->id);
          if (!row || row->status == store::ExperimentStatus::kCancelled) run->cancelled = true;
        }
        return run->cancelled.load();
      };
      hooks.on_progress = [&](const experiment::Progress& p) {
        const double now = Now();
        if (now - last_publish < 0.5 && p.done < p.total) return;
        last_publish = now;
        msg::ExperimentProgress m;
        m.experiment_id(run->id);
        m.status(msg::STATUS_RUNNING);
        m.evaluations_done(p.done);
        m.evaluations_total(p.total);
        m.generation(p.generation);
        m.best_fitness(p.best_fitness);
        m.evaluations_per_s(p.evaluations_per_s);
        m.eta_s(p.eta_s);
        dds_->progress.Write(m);
      };
      spdlog::info("experiment {} running", run->id);
      experiment::RunOutcome outcome;
      try {
        outcome = experiment::RunExperiment(*store, run->id, evaluator, hooks);
      } catch (const dds::EvaluationStopped&) {
        outcome = experiment::RunOutcome::kStopped;
      }
      const auto row = store->GetExperiment(run->id);
      spdlog::info("experiment {} {}", run->id,
                   outcome == experiment::RunOutcome::kCompleted ? std::string("completed")
                   : row ? std::string(store::ToString(row->status))
                         : std::string("gone"));
      if (row) {
        msg::ExperimentProgress m;
        m.experiment_id(run->id);
        m.status(ToMsg(row->status));
        m.evaluations_done(row->evaluations_done);
        m.evaluations_total(row->evaluations_total);
        m.best_fitness(row->best_fitness.value_or(0.0));
        dds_->progress.Write(m);
      }
    } catch (const std::exception& e) {
      run->errored = true;
      spdlog::error("experiment {} failed: {}", run->id, e.what());
      try {
        auto store = store::Store::Open(config_.db_path);
        store->Transition(run->id,
                          {store::ExperimentStatus::kQueued, store::ExperimentStatus::kRunning},
                          store::ExperimentStatus::kFailed, e.what());
      } catch (const std::exception& e2) {
        spdlog::error("experiment {}: could not mark it failed: {}", run->id, e2.what());
      }
    }
    if (!run->lease_lost) {
      try {
        store::Store::Open(config_.db_path)->ReleaseLease(run->id, config_.owner);
      } catch (const std::exception& e) {
        spdlog::warn("experiment {}: could not give up its lease (it expires by itself): {}",
                     run->id, e.what());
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
    ids = scan_store_->ExperimentsWithStatus(
        {store::ExperimentStatus::kQueued, store::ExperimentStatus::kRunning});
  } catch (const std::exception& e) {
    spdlog::warn("database scan failed: {}", e.what());
    scan_store_.reset();  // reopen on the next scan
    return;
  }
  std::vector<std::int64_t> candidates;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Reap finished runs.
    for (auto it = runs_.begin(); it != runs_.end();) {
      if (it->second->finished) {
        if (it->second->thread.joinable()) it->second->thread.join();
        // One that failed but could not be marked failed (a full disk) is still queued or
        // running in the database: it is tried again, but not at every scan.
        if (it->second->errored) retry_after_[it->first] = Now() + kRetryAfterErrorS;
        it = runs_.erase(it);
      } else {
        ++it;
      }
    }
    if (stop_) return;
    const double now = Now();
    for (auto id : ids) {
      const auto wait = retry_after_.find(id);
      if (wait != retry_after_.end() && wait->second > now) continue;
      if (!runs_.count(id)) candidates.push_back(id);
    }
  }
  // The leases are taken outside the lock: the database may keep us waiting.
  for (auto id : candidates) {
    bool held = false;
    try {
      held = scan_store_->AcquireLease(id, config_.owner, config_.lease_s);
    } catch (const std::exception& e) {
      spdlog::warn("experiment {}: could not take its lease: {}", id, e.what());
      scan_store_.reset();
      return;
    }
    if (!held) continue;  // another service runs it
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) {
      scan_store_->ReleaseLease(id, config_.owner);
      break;
    }
    StartExperiment(id);
    runs_[id]->lease_renewed = Now();
  }
}

// Renews the lease of every experiment this service runs. A lease another service took, or
// one that could not be renewed for lease_s, stops the experiment here.
void EvolutionApp::RenewLeases() {
  std::vector<std::shared_ptr<Run_>> runs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, r] : runs_)
      if (!r->finished && !r->lease_lost) runs.push_back(r);
  }
  for (const auto& r : runs) {
    const double now = Now();
    try {
      if (!scan_store_) scan_store_ = store::Store::Open(config_.db_path);
      if (scan_store_->AcquireLease(r->id, config_.owner, config_.lease_s)) {
        r->lease_renewed = now;
        continue;
      }
      spdlog::warn("experiment {}: another service holds its lease now; stopping it here", r->id);
      r->lease_lost = true;
    } catch (const std::exception& e) {
      spdlog::warn("experiment {}: could not renew its lease: {}", r->id, e.what());
      scan_store_.reset();
      if (now - r->lease_renewed >= config_.lease_s) {
        spdlog::warn("experiment {}: lease unrenewed for {} s; stopping it here", r->id, config_.lease_s);
        r->lease_lost = true;
      }
    }
  }
}

void EvolutionApp::Run() {
  spdlog::info(
      "database {} (as {}, leases {} s), {}", config_.db_path, config_.owner, config_.lease_s,
      dds_->participant.profiles_loaded() ? "XML QoS profiles" : "built-in QoS (no profile file)");
  double last_scan = 0;
  while (!stop_) {
    const double now = Now();
    if (now - last_renewal_ >= config_.lease_s / 3) {
      last_renewal_ = now;
      RenewLeases();
    }
    if (now - last_scan >= config_.poll_period_s) {
      last_scan = now;
      ScanDatabase();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

}  // namespace evogait::evolution
