// The one pool of worker threads that trials run on, in every program that runs them (the
// in-process evaluator, the simulator worker, the gateway's local farm). A fixed number of
// threads take tasks first in, first out. The destructor lets the running tasks finish, drops
// the queued ones and joins.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace evogait {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // at least 1
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Queues a task. Tasks must not throw (an escaping exception ends the program); they catch
  // and report their own errors.
  void Submit(std::function<void()> task);

  int threads() const { return static_cast<int>(threads_.size()); }
  int busy() const;            // tasks running now
  std::size_t queued() const;  // tasks waiting for a thread

 private:
  void Loop();

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> queue_;
  int busy_ = 0;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace evogait
