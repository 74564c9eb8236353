#include "evogait/local_evaluator/local_evaluator.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>

#include "evogait/common/error.h"
#include "evogait/engines/run_job.h"

namespace evogait::experiment {

EvaluationOutcome RunJob(const sim::SimModel& model, const EvaluationJob& job,
                         const std::string& worker) {
  EvaluationOutcome out;
  out.worker = worker;
  const auto start = std::chrono::steady_clock::now();
  static_cast<sim::JobResult&>(out) = engines::RunJob(model, job);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

struct LocalEvaluator::Counters {
  std::atomic<int> busy{0};
  std::atomic<long long> completed{0};
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::string host;
};

LocalEvaluator::LocalEvaluator(std::shared_ptr<const sim::SimModel> model, int threads,
                               std::string worker_name)
    : model_(std::move(model)),
      worker_(std::move(worker_name)),
      counters_(std::make_unique<Counters>()),
      pool_(std::make_unique<ThreadPool>(threads)) {
  if (!model_) ThrowInvalid("LocalEvaluator: no robot model");
  char host[256] = {};
  counters_->host = gethostname(host, sizeof(host) - 1) == 0 ? host : "localhost";
}

LocalEvaluator::~LocalEvaluator() { pool_.reset(); }

std::vector<WorkerInfo> LocalEvaluator::Workers() {
  WorkerInfo w;
  w.worker_id = worker_;
  w.host = counters_->host;
  w.capacity = pool_->threads();
  w.busy = counters_->busy.load();
  w.completed = counters_->completed.load();
  const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - counters_->started).count();
  w.evaluations_per_s = age > 0 ? static_cast<double>(w.completed) / age : 0.0;
  w.last_seen_s_ago = 0.0;  // this process is the worker
  return {w};
}

void LocalEvaluator::Evaluate(
    const std::vector<EvaluationJob>& jobs,
    const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done) {
  // Finished jobs come back through `done`; the calling thread hands them to on_done one at a
  // time. After a failure no new job starts, and the jobs in flight are waited for, since they
  // refer to `jobs`.
  struct Done {
    std::size_t index;
    std::optional<EvaluationOutcome> outcome;
    std::exception_ptr error;
  };
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<Done> done;
  bool failed = false;
  std::size_t started = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    ++started;
    pool_->Submit([&, i] {
      Done d{i, std::nullopt, nullptr};
      bool skip = false;
      {
        std::lock_guard<std::mutex> lock(mutex);
        skip = failed;
      }
      if (!skip) {
        ++counters_->busy;
        try {
          d.outcome = RunJob(*model_, jobs[i], worker_);
          ++counters_->completed;
        } catch (...) {
          d.error = std::current_exception();
        }
        --counters_->busy;
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        done.push_back(std::move(d));
      }
      cv.notify_all();
    });
  }
  std::exception_ptr error;
  for (std::size_t received = 0; received < started; ++received) {
    Done d;
    {
      std::unique_lock<std::mutex> lock(mutex);
      cv.wait(lock, [&] { return !done.empty(); });
      d = std::move(done.front());
      done.pop_front();
    }
    if (error) continue;
    try {
      if (d.error) std::rethrow_exception(d.error);
      if (d.outcome) on_done(d.index, *d.outcome);
    } catch (...) {
      error = std::current_exception();
      std::lock_guard<std::mutex> lock(mutex);
      failed = true;
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace evogait::experiment
