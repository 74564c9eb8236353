#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "evogait/common/error.h"
#include "evogait/sim/trial_json.h"
#include "farm.h"

namespace evogait::gateway {
namespace {

using Clock = std::chrono::steady_clock;

std::string HostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "localhost";
  return buf;
}

}  // namespace

struct LocalFarm::State {
  std::shared_ptr<const sim::SimModel> model;
  int threads = 1;
  std::string worker_id;
  std::string host;
  Clock::time_point started = Clock::now();
  std::mutex mutex;
  std::condition_variable slot_freed;
  int busy = 0;
  long long completed = 0;
};

LocalFarm::LocalFarm(std::shared_ptr<const sim::SimModel> model, int threads, std::string worker_id)
    : state_(std::make_shared<State>()) {
  if (!model) ThrowInvalid("LocalFarm: no robot model");
  state_->model = std::move(model);
  state_->threads = std::max(1, threads);
  state_->worker_id = std::move(worker_id);
  state_->host = HostName();
}

std::vector<WorkerInfo> LocalFarm::Workers() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  WorkerInfo w;
  w.worker_id = state_->worker_id;
  w.host = state_->host;
  w.capacity = state_->threads;
  w.busy = state_->busy;
  w.completed = state_->completed;
  const double age = std::chrono::duration<double>(Clock::now() - state_->started).count();
  w.evaluations_per_s = age > 0 ? static_cast<double>(state_->completed) / age : 0.0;
  w.last_seen_s_ago = 0.0;  // this process is the worker
  return {w};
}

FarmEvaluation LocalFarm::Evaluate(const gait::Genome& genome, const sim::TrialOptions& options,
                                   bool record, double timeout_s) {
  // A worker rejects a request it cannot run before taking a slot.
  gait::Validate(genome);
  sim::Validate(options);
  State& s = *state_;
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    const auto wait = std::chrono::duration<double>(std::max(0.0, timeout_s));
    if (!s.slot_freed.wait_for(lock, wait, [&] { return s.busy < s.threads; }))
      throw Error(
          ErrorCode::kResourceExhausted,
          "worker " + s.worker_id + ": no free slot within " + std::to_string(timeout_s) + " s");
    ++s.busy;
  }
  // Frees the slot however the trial ends.
  struct Release {
    State& s;
    bool done = false;
    ~Release() {
      {
        std::lock_guard<std::mutex> lock(s.mutex);
        --s.busy;
        if (done) ++s.completed;
      }
      s.slot_freed.notify_one();
    }
  } release{s};

  FarmEvaluation out;
  out.worker = s.worker_id;
  const auto start = Clock::now();
  if (record) {
    sim::Trajectory trajectory;
    out.result = sim::EvaluateGait(*s.model, genome, options, &trajectory);
    out.trajectory = sim::ToJson(trajectory);
  } else {
    out.result = sim::EvaluateGait(*s.model, genome, options);
  }
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  release.done = true;
  return out;
}

}  // namespace evogait::gateway
