#include "evogait/common/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

namespace evogait {

// Every submitted task runs once, on the pool's own threads, at most `threads` at a time.
TEST(ThreadPool, RunsEveryTaskOnItsThreads) {
  std::mutex m;
  std::condition_variable cv;
  std::set<std::thread::id> ids;
  std::atomic<int> running{0}, max_running{0}, done{0};
  {
    ThreadPool pool(3);
    EXPECT_EQ(pool.threads(), 3);
    for (int i = 0; i < 30; ++i)
      pool.Submit([&] {
        const int now = ++running;
        int prev = max_running.load();
        while (now > prev && !max_running.compare_exchange_weak(prev, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        {
          std::lock_guard<std::mutex> lock(m);
          ids.insert(std::this_thread::get_id());
        }
        --running;
        ++done;
        cv.notify_all();
      });
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return done == 30; });
  }
  EXPECT_EQ(done, 30);
  EXPECT_LE(max_running, 3);
  EXPECT_LE(ids.size(), 3u);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);
}

// busy() and queued() report the running and waiting tasks; the destructor drops the queued
// ones and waits for the running one.
TEST(ThreadPool, ReportsLoadAndDropsQueuedTasksOnDestruction) {
  std::mutex m;
  std::condition_variable cv;
  bool release = false, started = false;
  std::atomic<int> ran{0};
  std::thread releaser;
  {
    ThreadPool pool(1);
    pool.Submit([&] {
      std::unique_lock<std::mutex> lock(m);
      started = true;
      cv.notify_all();
      cv.wait(lock, [&] { return release; });
      ++ran;
    });
    for (int i = 0; i < 4; ++i) pool.Submit([&] { ++ran; });
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return started; });
    }
    EXPECT_EQ(pool.busy(), 1);
    EXPECT_EQ(pool.queued(), 4u);
    releaser = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::lock_guard<std::mutex> lock(m);
      release = true;
      cv.notify_all();
    });
  }  // destructor: the running task finishes, the four queued ones never run
  releaser.join();
  EXPECT_EQ(ran, 1);
}

// A pool asked for no threads still has one.
TEST(ThreadPool, AtLeastOneThread) {
  EXPECT_EQ(ThreadPool(0).threads(), 1);
}

}  // namespace evogait
