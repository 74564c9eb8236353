// The dispatcher's bookkeeping on its own: no DDS, time passed in by the test.
#include "evogait/dds/dispatcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace evogait::dds {
namespace {

TaskKey T(std::int64_t e, int i) {
  return {e, 0, i};
}

std::map<std::string, int> PerWorker(const std::vector<Assignment>& a) {
  std::map<std::string, int> n;
  for (const auto& x : a) ++n[x.worker_id];
  return n;
}

}  // namespace

// A live worker is kept at capacity + prefetch; nothing goes to a worker never seen.
TEST(Dispatcher, FillsEachWorkerToCapacityPlusPrefetch) {
  Dispatcher d({3.0, 300.0, 1});
  for (int i = 0; i < 10; ++i) d.Enqueue(T(1, i));
  EXPECT_TRUE(d.Assign(0.0).empty());
  d.WorkerSeen("a", 2, 0.0);
  d.WorkerSeen("b", 1, 0.0);
  const auto first = d.Assign(0.0);
  EXPECT_EQ(PerWorker(first), (std::map<std::string, int>{{"a", 3}, {"b", 2}}));
  EXPECT_TRUE(d.Assign(0.1).empty());  // full
  EXPECT_EQ(d.queued(), 5u);
  EXPECT_EQ(d.in_flight(), 5u);
  // One result frees one slot on that worker, which gets the next task at once.
  ASSERT_TRUE(d.Complete(first[0].request_id));
  const auto next = d.Assign(0.2);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].worker_id, first[0].worker_id);
}

// A task whose request timed out on a live worker is sent again with a new request id; the
// first result of either attempt completes it and the other is ignored.
TEST(Dispatcher, ResendsAfterARequestTimesOut) {
  Dispatcher d({1000.0, 10.0, 0});
  d.WorkerSeen("slow", 1, 0.0);
  d.Enqueue(T(1, 0));
  const auto first = d.Assign(0.0);
  ASSERT_EQ(first.size(), 1u);
  d.WorkerSeen("slow", 1, 5.0);
  EXPECT_TRUE(d.ExpireWorkers(5.0).empty());
  EXPECT_TRUE(d.Assign(5.0).empty());  // not yet timed out
  d.WorkerSeen("slow", 1, 11.0);
  EXPECT_TRUE(d.ExpireWorkers(11.0).empty());  // the worker lives; the request timed out
  const auto second = d.Assign(11.0);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].task, first[0].task);
  EXPECT_NE(second[0].request_id, first[0].request_id);
  // The late first attempt answers first: it completes the task...
  const auto done = d.Complete(first[0].request_id);
  ASSERT_TRUE(done);
  EXPECT_EQ(*done, T(1, 0));
  // ...and the second attempt's result is a duplicate.
  EXPECT_FALSE(d.Complete(second[0].request_id));
  EXPECT_EQ(d.in_flight(), 0u);
  EXPECT_EQ(d.queued(), 0u);
}

// A request the worker never got (sent before its reader matched, say): once the worker says it
// is idle lost_after_s after the request was sent, the trial goes out again; an idle report
// sooner, or a busy one later, does not count.
TEST(Dispatcher, ResendsWhatAnIdleWorkerNeverGot) {
  DispatcherOptions o;
  o.prefetch = 0;
  o.lost_after_s = 2.0;
  Dispatcher d(o);
  d.WorkerSeen("w", 1, 0.0, 0);
  d.Enqueue(T(1, 0));
  const auto first = d.Assign(0.0);
  ASSERT_EQ(first.size(), 1u);
  d.WorkerSeen("w", 1, 1.5, 0);  // idle, but too soon to tell
  d.ExpireWorkers(1.5);
  EXPECT_TRUE(d.Assign(1.5).empty());
  d.WorkerSeen("w", 1, 2.5, 1);  // busy: it has the trial
  d.ExpireWorkers(2.5);
  EXPECT_TRUE(d.Assign(2.5).empty());
  d.WorkerSeen("w", 1, 3.0, -1);  // a status without the count says nothing
  d.ExpireWorkers(3.0);
  EXPECT_TRUE(d.Assign(3.0).empty());
  d.WorkerSeen("w", 1, 3.5, 0);  // idle 3.5 s after the send: it never got it
  EXPECT_TRUE(d.ExpireWorkers(3.5).empty()) << "the worker is alive";
  const auto second = d.Assign(3.5);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].task, first[0].task);
  EXPECT_EQ(second[0].worker_id, "w");
  EXPECT_NE(second[0].request_id, first[0].request_id);
  ASSERT_TRUE(d.Complete(second[0].request_id));
  EXPECT_FALSE(d.Complete(first[0].request_id));
}

// A silent worker is declared dead; its trials go back to the front of the queue and to the
// others; its late results still count once, and never twice.
TEST(Dispatcher, DeadWorkersTrialsGoToOthers) {
  Dispatcher d({3.0, 300.0, 0});
  d.WorkerSeen("victim", 2, 0.0);
  for (int i = 0; i < 3; ++i) d.Enqueue(T(1, i));
  const auto lost = d.Assign(0.0);
  ASSERT_EQ(lost.size(), 2u);
  d.WorkerSeen("survivor", 1, 3.5);
  EXPECT_EQ(d.ExpireWorkers(3.5), std::vector<std::string>{"victim"});
  const auto resent = d.Assign(3.5);
  ASSERT_EQ(resent.size(), 1u);
  EXPECT_EQ(resent[0].worker_id, "survivor");
  EXPECT_EQ(resent[0].task, lost[0].task);  // the front of the queue: the oldest lost trial
  // A late result from the dead worker for its second trial still completes it, once.
  EXPECT_TRUE(d.Complete(lost[1].request_id));
  EXPECT_FALSE(d.Complete(lost[1].request_id));
  EXPECT_TRUE(d.Complete(resent[0].request_id));
  EXPECT_EQ(d.queued(), 1u);  // T(1, 2) still waits
}

// Unknown and malformed request ids complete nothing.
TEST(Dispatcher, UnknownResultsAreIgnored) {
  Dispatcher d;
  d.WorkerSeen("w", 1, 0.0);
  d.Enqueue(T(1, 0));
  ASSERT_EQ(d.Assign(0.0).size(), 1u);
  EXPECT_FALSE(d.Complete("gateway-123-4"));
  EXPECT_FALSE(d.Complete("9-0-0-77"));  // a task nobody queued
  EXPECT_FALSE(d.Complete(""));
  EXPECT_EQ(d.in_flight(), 1u);
}

// Dropping an experiment (cancelled) forgets its queued and running trials: they are not sent,
// their results are ignored, and the other experiment's work is untouched.
TEST(Dispatcher, DroppedExperimentsTrialsAreForgotten) {
  Dispatcher d({3.0, 300.0, 0});
  d.WorkerSeen("w", 2, 0.0);
  for (int i = 0; i < 4; ++i) {
    d.Enqueue(T(1, i));
    d.Enqueue(T(2, i));
  }
  const auto running = d.Assign(0.0);
  ASSERT_EQ(running.size(), 2u);
  d.DropExperiment(1);
  for (const auto& a : running) {
    if (a.task.experiment_id == 1) {
      EXPECT_FALSE(d.Complete(a.request_id));
    }
  }
  std::set<std::int64_t> experiments;
  for (int round = 0; round < 4; ++round)
    for (const auto& a : d.Assign(1.0 + round)) {
      experiments.insert(a.task.experiment_id);
      d.Complete(a.request_id);
    }
  EXPECT_EQ(experiments, std::set<std::int64_t>{2});
  EXPECT_EQ(d.queued(), 0u);
}

// Experiments share the workers round robin: with three experiments queued, every window of
// three consecutive assignments serves each of them once.
TEST(Dispatcher, ExperimentsShareWorkersFairly) {
  Dispatcher d({3.0, 300.0, 0});
  for (std::int64_t e = 1; e <= 3; ++e)
    for (int i = 0; i < 5; ++i) d.Enqueue(T(e, i));
  d.WorkerSeen("w", 1, 0.0);
  std::vector<std::int64_t> order;
  for (int step = 0; step < 15; ++step) {
    const auto a = d.Assign(step);
    ASSERT_EQ(a.size(), 1u) << "step " << step;
    order.push_back(a[0].task.experiment_id);
    ASSERT_TRUE(d.Complete(a[0].request_id));
  }
  for (std::size_t k = 0; k + 3 <= order.size(); k += 3)
    EXPECT_EQ((std::set<std::int64_t>{order[k], order[k + 1], order[k + 2]}),
              (std::set<std::int64_t>{1, 2, 3}))
        << "window " << k;
}

// Enqueuing a task twice queues it once.
TEST(Dispatcher, EnqueueIsIdempotent) {
  Dispatcher d;
  d.Enqueue(T(1, 0));
  d.Enqueue(T(1, 0));
  EXPECT_EQ(d.queued(), 1u);
}

TEST(Dispatcher, WorkerSeenTellsANewWorkerFromAKnownOne) {
  Dispatcher d(DispatcherOptions{.worker_timeout_s = 3.0});
  EXPECT_TRUE(d.WorkerSeen("a", 1, 0.0));
  EXPECT_FALSE(d.WorkerSeen("a", 1, 1.0));  // a heartbeat of a known worker
  EXPECT_TRUE(d.WorkerSeen("b", 2, 1.0));
  EXPECT_EQ(d.live_workers(), 2u);
  d.WorkerSeen("b", 2, 4.5);
  EXPECT_EQ(d.ExpireWorkers(4.5), std::vector<std::string>{"a"});  // silent for 3.5 s
  EXPECT_EQ(d.live_workers(), 1u);
  EXPECT_TRUE(d.WorkerSeen("a", 1, 5.0));  // back after it expired: new again
}

TEST(Dispatcher, FewerTrialsThanSlotsReachEveryWorker) {
  // Eight workers with one running and one prefetch slot each, and a generation of eight: one
  // trial per worker, not two each for the first four.
  Dispatcher d;
  for (int i = 0; i < 8; ++i) d.WorkerSeen(std::string("w").append(std::to_string(i)), 1, 0.0);
  for (int i = 0; i < 8; ++i) d.Enqueue({1, 0, i});
  const auto a = d.Assign(0.0);
  ASSERT_EQ(a.size(), 8u);
  std::map<std::string, int> per_worker;
  for (const auto& x : a) ++per_worker[x.worker_id];
  EXPECT_EQ(per_worker.size(), 8u);
  for (const auto& [w, n] : per_worker) EXPECT_EQ(n, 1) << w;
  // Three more, fewer than the workers: a generation's tail is not prefetched, so each waits for
  // the first worker that frees its running slot.
  for (int i = 8; i < 11; ++i) d.Enqueue({1, 0, i});
  EXPECT_TRUE(d.Assign(0.0).empty());
  ASSERT_TRUE(d.Complete(a[5].request_id));
  const auto b = d.Assign(0.1);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].worker_id, a[5].worker_id);
  // Twenty more: now the queue is longer than the farm, and every prefetch slot fills.
  for (int i = 11; i < 31; ++i) d.Enqueue({1, 0, i});
  const auto c = d.Assign(0.2);
  EXPECT_EQ(c.size(), 8u);  // one prefetch slot on each of the eight workers
  std::set<std::string> got;
  for (const auto& x : c) got.insert(x.worker_id);
  EXPECT_EQ(got.size(), 8u);
}

TEST(Dispatcher, PrefetchesOnlyWhileTrialsAreShort) {
  Dispatcher d({3.0, 300.0, 1, 0.05});
  d.WorkerSeen("a", 1, 0.0);
  d.WorkerSeen("b", 1, 0.0);
  for (int i = 0; i < 20; ++i) d.Enqueue(T(1, i));
  EXPECT_TRUE(d.prefetching());  // nothing timed yet
  const auto first = d.Assign(0.0);
  ASSERT_EQ(first.size(), 4u);  // one running and one prefetched trial on each worker
  EXPECT_NE(first[0].worker_id, first[1].worker_id);
  for (int i = 0; i < 5; ++i) d.TrialTime(0.25);  // 10 s trials take about 0.25 s
  EXPECT_FALSE(d.prefetching());
  // Both running trials finish: each worker starts its prefetched one, and gets no new prefetch.
  ASSERT_TRUE(d.Complete(first[0].request_id));
  ASSERT_TRUE(d.Complete(first[1].request_id));
  EXPECT_TRUE(d.Assign(0.1).empty());
  for (int i = 0; i < 40; ++i) d.TrialTime(0.001);  // short trials again
  EXPECT_TRUE(d.prefetching());
  EXPECT_EQ(d.Assign(0.2).size(), 2u);  // the prefetch slots fill again
  d.TrialTime(std::nan(""));            // not a time: ignored
  EXPECT_TRUE(d.prefetching());
}

}  // namespace evogait::dds
