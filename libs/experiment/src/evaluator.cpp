#include "evogait/experiment/evaluator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace evogait::experiment {

LocalEvaluator::LocalEvaluator(std::shared_ptr<const sim::SimModel> model, int threads, std::string worker_name)
    : model_(std::move(model)), threads_(std::max(1, threads)), worker_(std::move(worker_name)) {}

void LocalEvaluator::Evaluate(const std::vector<EvaluationJob>& jobs,
                              const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex done_mutex;
  std::exception_ptr error;
  auto work = [&] {
    while (!failed) {
      const std::size_t i = next++;
      if (i >= jobs.size()) return;
      EvaluationOutcome out;
      out.worker = worker_;
      const auto start = std::chrono::steady_clock::now();
      try {
        const auto e = sim::EvaluateGenome(*model_, jobs[i].genome, jobs[i].options, jobs[i].robust);
        out.result = e.summary;
        if (!e.conditions.empty()) out.conditions_json = e.ConditionsJson().dump();
      } catch (...) {
        std::lock_guard<std::mutex> lock(done_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::lock_guard<std::mutex> lock(done_mutex);
      if (failed) return;
      try {
        on_done(i, out);
      } catch (...) {
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int n = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads_), jobs.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace evogait::experiment
