// Which trial runs on which simulator worker: pure bookkeeping, no DDS and no clock of its own
// (callers pass the time), so it is tested on its own.
//
// - Workers are known from their status heartbeats. A worker silent for longer than
//   `worker_timeout_s` is dead: its trials in flight go back to the front of their queues.
// - Each live worker is kept full: up to capacity + prefetch trials in flight, so a new trial is
//   already waiting when one finishes. Running slots are filled on every worker before any
//   prefetch slot, one trial per worker in turn, so a generation smaller than the farm still
//   reaches every worker. Prefetch slots are used only for short trials (prefetch_below_s).
// - Experiments share the workers fairly: assignments take one trial from each experiment with
//   work in turn (round robin).
// - A request a live worker never got (sent before its reader matched the request writer, or
//   lost on the way) is sent again once the worker reports itself idle lost_after_s after it
//   was sent: a worker that had it would be running it or would have answered by then.
// - Every attempt has its own request id. The first result for a task completes it; results for
//   other attempts of a completed task (a worker thought dead that was only slow) are ignored.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace evogait::dds {

struct TaskKey {
  std::int64_t experiment_id;
  int generation;
  int individual;
  auto operator<=>(const TaskKey&) const = default;
};

struct Assignment {
  std::string request_id;
  std::string worker_id;
  TaskKey task;
};

struct DispatcherOptions {
  double worker_timeout_s = 3.0;
  double request_timeout_s = 300.0;  // re-dispatch a trial in flight this long on a live worker
  int prefetch = 1;
  // Prefetching hides the dispatch round trip (about a millisecond on loopback), which only
  // matters for short trials; for long ones it gains nothing, and at a generation's end a
  // prefetched trial waits behind a long one while another worker idles. So prefetch slots are
  // used only while the recent trials (a moving average of their wall time) take less than this.
  double prefetch_below_s = 0.05;
  // A trial sent this long before its live worker said it was idle is one it never got.
  double lost_after_s = 2.0;
};

class Dispatcher {
 public:
  explicit Dispatcher(DispatcherOptions options = {}) : options_(options) {}

  // Returns true when the worker was not known (a new worker, or one back after it expired).
  // busy: the trials it reports running now (0: idle; negative: not reported).
  bool WorkerSeen(const std::string& worker_id, int capacity, double now_s, int busy = -1);
  std::size_t live_workers() const { return workers_.size(); }
  // Declares silent workers dead and requeues their trials; returns the dead workers' ids.
  std::vector<std::string> ExpireWorkers(double now_s);
  void Enqueue(const TaskKey& task);
  // Drops every queued or running trial of an experiment (cancelled or stopped).
  void DropExperiment(std::int64_t experiment_id);
  std::vector<Assignment> Assign(double now_s);
  // The task a result completes, or nothing for an unknown, late or duplicate result.
  std::optional<TaskKey> Complete(const std::string& request_id);
  // The wall time a worker reported for a finished request (for the prefetch rule).
  void TrialTime(double wall_s);
  bool prefetching() const {
    return trials_timed_ == 0 || mean_trial_s_ < options_.prefetch_below_s;
  }

  struct WorkerView {
    std::string worker_id;
    int capacity;
    int in_flight;
    double last_seen_s;
  };
  std::vector<WorkerView> Workers() const;
  std::size_t queued() const;
  std::size_t in_flight() const { return in_flight_.size(); }

 private:
  struct Worker {
    int capacity = 0;
    double last_seen_s = 0;
    double idle_reported_s = -1e300;  // when it last reported no trial running
    std::set<std::string> requests;
  };
  struct Flight {
    TaskKey task;
    std::string worker_id;
    double sent_s;
  };
  void Requeue(const TaskKey& t);
  std::optional<TaskKey> NextTask();  // the next open queued trial, experiments in turn

  DispatcherOptions options_;
  std::map<std::string, Worker> workers_;
  std::map<std::int64_t, std::deque<TaskKey>> queues_;  // per experiment
  std::int64_t next_experiment_ = 0;                    // round-robin cursor over experiments
  std::string next_worker_;                             // the worker that got the last trial
  std::map<std::string, Flight> in_flight_;             // by request id
  std::set<TaskKey> open_;                              // queued or in flight, not completed
  std::uint64_t next_request_ = 0;
  double mean_trial_s_ = 0.0;  // moving average of the reported trial wall times
  std::uint64_t trials_timed_ = 0;
};

}  // namespace evogait::dds
