// The simulator service: a stateless worker on the DDS domain. It announces itself and its
// capacity on evogait/worker_status twice a second, takes the evaluation requests addressed to
// it, runs up to `threads` trials at once and publishes each result. A bad request (invalid
// genome or options, unknown protocol version) gets an error result, never a crash.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

#include "evogait/common/thread_pool.h"
#include "evogait/sim/sim_model.h"

namespace evogait::simulator {

struct WorkerConfig {
  std::string worker_id;  // empty: <host>-<pid>
  int threads = 1;
  double status_period_s = 0.5;
};

class WorkerApp {
 public:
  WorkerApp(WorkerConfig config, std::shared_ptr<const sim::SimModel> model);
  ~WorkerApp();
  // Blocks until Stop() is called (from a signal handler's flag watcher or another thread).
  void Run();
  void Stop();
  const std::string& worker_id() const { return config_.worker_id; }

 private:
  struct Dds;
  void RunRequest(const void* request);  // msg::EvaluationRequest
  void PublishStatus();

  WorkerConfig config_;
  std::shared_ptr<const sim::SimModel> model_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<ThreadPool> pool_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::atomic<bool> stop_{false};
  std::atomic<unsigned long long> completed_{0};
  double started_s_ = 0.0;
};

}  // namespace evogait::simulator
