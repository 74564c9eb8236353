#include "evogait/dds/dispatcher.h"

#include <algorithm>
#include <cstdio>

namespace evogait::dds {

bool Dispatcher::WorkerSeen(const std::string& worker_id, int capacity, double now_s, int busy) {
  const auto [it, added] = workers_.try_emplace(worker_id);
  Worker& w = it->second;
  w.capacity = std::max(0, capacity);
  w.last_seen_s = now_s;
  if (busy == 0) w.idle_reported_s = now_s;
  return added;
}

void Dispatcher::Requeue(const TaskKey& t) {
  if (open_.count(t)) queues_[t.experiment_id].push_front(t);
}

std::vector<std::string> Dispatcher::ExpireWorkers(double now_s) {
  std::vector<std::string> dead;
  // Lost trials go back to the front of their queues in (generation, individual) order, ahead
  // of the trials that were never sent.
  std::vector<TaskKey> lost;
  for (auto it = workers_.begin(); it != workers_.end();) {
    if (now_s - it->second.last_seen_s <= options_.worker_timeout_s) {
      ++it;
      continue;
    }
    dead.push_back(it->first);
    for (const auto& r : it->second.requests) {
      auto f = in_flight_.find(r);
      if (f == in_flight_.end()) continue;
      lost.push_back(f->second.task);
      in_flight_.erase(f);
    }
    it = workers_.erase(it);
  }
  // Trials in flight too long on a live worker, or that their worker never got, are sent again
  // (the first result wins).
  for (auto it = in_flight_.begin(); it != in_flight_.end();) {
    const auto worker = workers_.find(it->second.worker_id);
    const bool never_got = worker != workers_.end() &&
                           worker->second.idle_reported_s >= it->second.sent_s + options_.lost_after_s;
    if (never_got || now_s - it->second.sent_s > options_.request_timeout_s) {
      const TaskKey t = it->second.task;
      auto w = workers_.find(it->second.worker_id);
      if (w != workers_.end()) w->second.requests.erase(it->first);
      it = in_flight_.erase(it);
      lost.push_back(t);
    } else {
      ++it;
    }
  }
  std::sort(lost.begin(), lost.end());
  for (auto t = lost.rbegin(); t != lost.rend(); ++t) Requeue(*t);
  return dead;
}

void Dispatcher::Enqueue(const TaskKey& task) {
  if (!open_.insert(task).second) return;
  queues_[task.experiment_id].push_back(task);
}

void Dispatcher::DropExperiment(std::int64_t experiment_id) {
  queues_.erase(experiment_id);
  for (auto it = open_.begin(); it != open_.end();)
    it = it->experiment_id == experiment_id ? open_.erase(it) : std::next(it);
  for (auto it = in_flight_.begin(); it != in_flight_.end();) {
    if (it->second.task.experiment_id == experiment_id) {
      auto w = workers_.find(it->second.worker_id);
      if (w != workers_.end()) w->second.requests.erase(it->first);
      it = in_flight_.erase(it);
    } else {
      ++it;
    }
  }
}

std::optional<TaskKey> Dispatcher::NextTask() {
  for (;;) {
    // Next experiment with queued work, round robin from the cursor.
    auto q = queues_.lower_bound(next_experiment_);
    std::size_t tried = 0;
    while (tried < queues_.size() && (q == queues_.end() || q->second.empty())) {
      if (q == queues_.end())
        q = queues_.begin();
      else
        ++q;
      ++tried;
    }
    if (q == queues_.end() || q->second.empty()) return std::nullopt;
    const TaskKey t = q->second.front();
    q->second.pop_front();
    next_experiment_ = q->first + 1;
    if (open_.count(t)) return t;
  }
}

// Two passes: the first fills every worker's running slots (its capacity), the second its
// prefetch slots. Each pass gives one trial per worker per round, starting after the worker that
// got the last one, so that when there are fewer trials than slots (a generation smaller than
// the farm) they spread over every worker instead of filling the first ones in id order. The
// second pass stops when no more trials are queued than there are workers: those last trials go
// to whichever worker frees a running slot first, as in an in-process thread pool.
std::vector<Assignment> Dispatcher::Assign(double now_s) {
  std::vector<Assignment> out;
  for (int pass = 0; pass < 2; ++pass) {
    bool assigned = true;
    while (assigned) {
      assigned = false;
      auto it = workers_.upper_bound(next_worker_);
      for (std::size_t n = 0; n < workers_.size(); ++n, ++it) {
        if (it == workers_.end()) it = workers_.begin();
        Worker& w = it->second;
        const int slots = w.capacity + (pass == 1 ? options_.prefetch : 0);
        if (static_cast<int>(w.requests.size()) >= slots) continue;
        // Nothing is prefetched for long trials (prefetching()) or at a generation's tail (no
        // more queued trials than workers): a trial bound early to a busy worker would wait
        // there while another worker idles.
        if (pass == 1 && (!prefetching() || queued() <= workers_.size())) return out;
        const std::optional<TaskKey> t = NextTask();
        if (!t) return out;
        Assignment a;
        a.request_id = std::to_string(t->experiment_id) + "-" + std::to_string(t->generation) +
                       "-" + std::to_string(t->individual) + "-" + std::to_string(next_request_++);
        a.worker_id = it->first;
        a.task = *t;
        w.requests.insert(a.request_id);
        in_flight_[a.request_id] = {*t, it->first, now_s};
        out.push_back(a);
        next_worker_ = it->first;
        assigned = true;
      }
    }
  }
  return out;
}

std::optional<TaskKey> Dispatcher::Complete(const std::string& request_id) {
  auto f = in_flight_.find(request_id);
  std::optional<TaskKey> task;
  if (f != in_flight_.end()) {
    task = f->second.task;
    auto w = workers_.find(f->second.worker_id);
    if (w != workers_.end()) w->second.requests.erase(request_id);
    in_flight_.erase(f);
  } else {
    // A result for an attempt we gave up on: still the first result if the task is open.
    // Request ids are "<experiment>-<generation>-<individual>-<attempt>".
    long long e = 0;
    int g = 0, i = 0;
    unsigned long long n = 0;
    if (std::sscanf(request_id.c_str(), "%lld-%d-%d-%llu", &e, &g, &i, &n) != 4)
      return std::nullopt;
    task = TaskKey{e, g, i};
  }
  if (!open_.erase(*task)) return std::nullopt;  // already completed or dropped
  // Forget other attempts of the same task.
  for (auto it = in_flight_.begin(); it != in_flight_.end();) {
    if (it->second.task == *task) {
      auto w = workers_.find(it->second.worker_id);
      if (w != workers_.end()) w->second.requests.erase(it->first);
      it = in_flight_.erase(it);
    } else {
      ++it;
    }
  }
  auto q = queues_.find(task->experiment_id);
  if (q != queues_.end())
    q->second.erase(std::remove(q->second.begin(), q->second.end(), *task), q->second.end());
  return task;
}

void Dispatcher::TrialTime(double wall_s) {
  if (!(wall_s >= 0.0)) return;  // NaN or negative: not a time
  // The first trials set the average; after that each one weighs a tenth.
  mean_trial_s_ = trials_timed_ == 0 ? wall_s : 0.9 * mean_trial_s_ + 0.1 * wall_s;
  ++trials_timed_;
}

std::vector<Dispatcher::WorkerView> Dispatcher::Workers() const {
  std::vector<WorkerView> v;
  for (const auto& [id, w] : workers_)
    v.push_back({id, w.capacity, static_cast<int>(w.requests.size()), w.last_seen_s});
  return v;
}

std::size_t Dispatcher::queued() const {
  std::size_t n = 0;
  for (const auto& [id, q] : queues_) n += q.size();
  return n;
}

}  // namespace evogait::dds
