// The experiment database: one SQLite file shared by the runner, the services and users'
// sqlite3 shells. Schema in db/migrations (embedded at build time), applied in order at open,
// each in its own transaction, the schema version kept in PRAGMA user_version. WAL mode,
// foreign keys on. Every evaluated genome is one row, written in its own transaction as soon as
// its trial ends, so a crash loses at most the trials still running.
//
// A Store is one connection; use it from one thread at a time (the callers serialise).
#pragma once

#include <array>
#include <initializer_list>
#include <map>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evogait/sim/trial_result.h"

namespace evogait::store {

inline constexpr std::size_t kGenes = 14;

// The life of an experiment: queued -> running -> completed | cancelled | failed. A failed or
// interrupted experiment may be resumed (failed -> running).
enum class ExperimentStatus { kQueued, kRunning, kCompleted, kCancelled, kFailed };
inline constexpr ExperimentStatus kExperimentStatuses[] = {
    ExperimentStatus::kQueued, ExperimentStatus::kRunning, ExperimentStatus::kCompleted,
    ExperimentStatus::kCancelled, ExperimentStatus::kFailed};
// "queued", "running", "completed", "cancelled", "failed": the text in the database and the API.
std::string_view ToString(ExperimentStatus s);
std::optional<ExperimentStatus> ExperimentStatusFromString(std::string_view s);
bool IsFinal(ExperimentStatus s);  // completed, cancelled or failed

struct ExperimentRow {
  std::int64_t id = 0;
  std::string name;
  std::string algorithm;
  std::string config_json;
  std::int64_t seed = 0;
  ExperimentStatus status = ExperimentStatus::kQueued;
  std::string error;
  std::int64_t evaluations_total = 0;
  std::int64_t evaluations_done = 0;  // derived: count of stored evaluations
  std::int64_t generations_done = 0;  // derived: count of logged generations
  std::optional<double> best_fitness;  // derived
  std::string created_at, started_at, finished_at;
};

struct EvaluationRow {
  std::int64_t id = 0;
  std::int64_t experiment_id = 0;
  int generation = 0;
  int individual = 0;
  std::array<double, kGenes> genes{};  // gait::GeneSpecs order: Table I, then the feedback gains
  sim::TrialResult result;             // one column per row of sim::kIndicators
  double wall_time_s = 0;
  std::string conditions_json;  // empty for one nominal trial
  std::string worker;
  std::string created_at;
};

struct GenerationRow {
  std::int64_t experiment_id = 0;
  int generation = 0;
  double best_fitness = 0, mean_fitness = 0, worst_fitness = 0, diversity = 0;
  int evaluations = 0;
  std::string finished_at;
};

// The Pareto front of one generation of a multi-objective experiment.
struct ParetoRow {
  std::int64_t experiment_id = 0;
  int generation = 0;
  double hypervolume = 0.0;
  std::string members_json;  // [{"evaluation_id", "objectives": {indicator: value}}]
};

struct CrosscheckRow {
  std::int64_t id = 0;
  std::int64_t evaluation_id = 0;
  std::string bullet_json, mujoco_json, agreement_json;
  std::string created_at;
};

// Who runs an experiment (migration 0011): times in Unix seconds.
struct LeaseRow {
  std::int64_t experiment_id = 0;
  std::string owner;
  double acquired_at_s = 0, heartbeat_at_s = 0, expires_at_s = 0;
};

struct EvaluationQuery {
  std::optional<int> generation;
  std::optional<bool> fell;
  std::optional<double> min_fitness;
  std::string order_by = "id";  // one of SortColumns()
  bool descending = false;
  int limit = 100;
  int offset = 0;
};

// The column names of the gene columns, in Table I order.
const std::array<std::string_view, kGenes>& GeneColumns();
// The columns evaluations can be sorted by: id, generation, individual, wall_time_s and every
// indicator.
const std::vector<std::string_view>& SortColumns();

struct OpenOptions {
  // How long a statement waits for another connection's write lock before it fails with
  // Error(kUnavailable) ("busy").
  double busy_timeout_s = 10.0;
  // Opens an existing file for reading only: no creation, no migration, no journal change
  // (evogait-db check).
  bool read_only = false;
  // synchronous=FULL instead of NORMAL. In WAL mode NORMAL never corrupts the database and
  // loses nothing when a process dies; on power loss or an OS crash it may lose the last
  // transactions committed before it (not yet synced to disk), never part of one. See
  // docs/operations/database.md for the measured cost of FULL.
  bool synchronous_full = false;
};

// Errors of every method: Error(kUnavailable) when another connection held the write lock
// longer than the busy timeout; Error(kFailedPrecondition) naming the file when it is
// read-only, corrupt or not a database; Error(kInternal) naming the file for anything else
// SQLite reports (a full disk says so).
class Store {
 public:
  // Opens (creating if needed) and migrates the database. Throws Error(kInternal) when SQLite
  // fails, Error(kFailedPrecondition) when the file is newer than this program, read-only,
  // corrupt or not a database.
  static std::unique_ptr<Store> Open(const std::string& path, const OpenOptions& options = {});
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  int SchemaVersion() const;
  static int LatestSchemaVersion();
  // Applies migrations up to `version` only (tests of the migration path).
  static std::unique_ptr<Store> OpenAtVersion(const std::string& path, int version,
                                              const OpenOptions& options = {});

  // PRAGMA integrity_check: "ok", or SQLite's list of problems.
  std::string IntegrityCheck() const;
  // Copies the whole database into a new file at `path` with SQLite's online backup API while
  // other connections go on reading and writing. The pages are copied in one read transaction,
  // so the copy is the consistent snapshot of one moment, and in WAL mode writers are never
  // blocked by it (a copy in several steps would restart at every write of another
  // connection, and never end under a steady load). Written to `path`.partial, then renamed:
  // `path` is never a half copy. Refuses an existing `path` with Error(kFailedPrecondition).
  // Returns the copy's size in pages.
  int Backup(const std::string& path) const;

  std::int64_t CreateExperiment(const std::string& name, const std::string& algorithm,
                                const std::string& config_json, std::int64_t seed,
                                std::int64_t evaluations_total);
  std::optional<ExperimentRow> GetExperiment(std::int64_t id) const;
  // Newest first. No status = all.
  std::vector<ExperimentRow> ListExperiments(std::optional<ExperimentStatus> status, int limit,
                                             int offset) const;
  std::int64_t CountExperiments(std::optional<ExperimentStatus> status) const;
  // Experiments per status (statuses with none are absent), in one query.
  std::map<ExperimentStatus, std::int64_t> CountExperimentsByStatus() const;
  // Every evaluation of every experiment.
  std::int64_t CountAllEvaluations() const;
  // Ids of experiments in any of the given states, oldest first.
  std::vector<std::int64_t> ExperimentsWithStatus(const std::vector<ExperimentStatus>& statuses) const;
  // A guarded transition: sets `to` (and `error`, and the start or finish time) only if the
  // experiment is in one of `from`, in one SQL statement, so that two processes racing (a cancel
  // landing while a run completes) can never overwrite each other: the first wins. Returns
  // whether the status changed; throws Error(kNotFound) if the experiment does not exist.
  bool Transition(std::int64_t id, std::initializer_list<ExperimentStatus> from, ExperimentStatus to,
                  const std::string& error = "");
  // Deletes the experiment with all its rows (evaluations, generations, fronts, crosschecks)
  // if it is in one of `from`, in one statement (the rows go by ON DELETE CASCADE). Returns
  // whether it was deleted; throws Error(kNotFound) if the experiment does not exist.
  bool DeleteExperiment(std::int64_t id, std::initializer_list<ExperimentStatus> from);


  // Takes or renews the lease on experiment `id` for `owner`, until now + ttl_s: it succeeds
  // when no one holds the lease, when `owner` holds it, or when its holder's lease has expired
  // (a holder that stopped renewing). One statement, so of two services racing for it one
  // wins. Returns whether `owner` holds it now; false also for an experiment that does not
  // exist. ttl_s must be positive. A non-empty `dead_owner` is a holder the caller knows has
  // died (a process of this host that is gone): its lease is taken even before it expires.
  bool AcquireLease(std::int64_t id, const std::string& owner, double ttl_s,
                    const std::string& dead_owner = "");
  // Gives the lease up if `owner` holds it (a service that stops or finishes), so another may
  // take the experiment at once. Returns whether it held it.
  bool ReleaseLease(std::int64_t id, const std::string& owner);
  std::optional<LeaseRow> GetLease(std::int64_t id) const;

  // Inserts one evaluation in its own transaction. Returns false (and changes nothing) if that
  // (experiment, generation, individual) is already stored: late duplicates are ignored.
  bool InsertEvaluation(const EvaluationRow& row);
  std::vector<EvaluationRow> Evaluations(std::int64_t experiment_id, const EvaluationQuery& q) const;
  std::vector<EvaluationRow> GenerationEvaluations(std::int64_t experiment_id, int generation) const;
  // Every `step`-th evaluation of the experiment in storing order (the 1st, the step+1-th, ...),
  // for plots of large experiments. step >= 1.
  std::vector<EvaluationRow> EvaluationsEvery(std::int64_t experiment_id, std::int64_t step) const;
  std::int64_t CountEvaluations(std::int64_t experiment_id, const EvaluationQuery& q) const;
  // Evaluations per second among the newest `max_rows` evaluations that were stored within
  // `window_s` of the newest one: (count - 1) / time spanned; 0 with fewer than two.
  double RecentEvaluationRate(std::int64_t experiment_id, double window_s, int max_rows) const;
  std::optional<EvaluationRow> Best(std::int64_t experiment_id) const;
  std::optional<EvaluationRow> GetEvaluation(std::int64_t evaluation_id) const;

  // Stores a crosscheck of an evaluation; returns its id. Error(kNotFound) for a missing
  // evaluation.
  std::int64_t InsertCrosscheck(const CrosscheckRow& row);
  // An evaluation's crosschecks, oldest first.
  std::vector<CrosscheckRow> Crosschecks(std::int64_t evaluation_id) const;

  // Inserts or keeps the existing row (idempotent on resume).
  void InsertGeneration(const GenerationRow& row);
  std::vector<GenerationRow> Generations(std::int64_t experiment_id) const;
  // Stores a generation's front (once: a replayed generation keeps the row it has).
  void InsertParetoFront(const ParetoRow& row);
  // The experiment's fronts, by generation.
  std::vector<ParetoRow> ParetoFronts(std::int64_t experiment_id) const;

 private:
  struct Impl;
  explicit Store(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace evogait::store
