// The experiment database: one SQLite file shared by the runner, the services and users'
// sqlite3 shells. Schema in db/migrations (embedded at build time), applied in order at open,
// each in its own transaction, the schema version kept in PRAGMA user_version. WAL mode,
// foreign keys on. Every evaluated genome is one row, written in its own transaction as soon as
// its trial ends, so a crash loses at most the trials still running.
//
// A Store is one connection; use it from one thread at a time (the callers serialise).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace evogait::store {

inline constexpr std::size_t kGenes = 10;

struct ExperimentRow {
  std::int64_t id = 0;
  std::string name;
  std::string algorithm;
  std::string config_json;
  std::int64_t seed = 0;
  std::string status;  // queued, running, completed, cancelled, failed
  std::string error;
  std::int64_t evaluations_total = 0;
  std::int64_t evaluations_done = 0;  // derived: count of stored evaluations
  std::optional<double> best_fitness;  // derived
  std::string created_at, started_at, finished_at;
};

struct EvaluationRow {
  std::int64_t id = 0;
  std::int64_t experiment_id = 0;
  int generation = 0;
  int individual = 0;
  std::array<double, kGenes> genes{};  // Table I order (see gait/genome.h)
  double distance_m = 0, speed_mps = 0, lateral_deviation_m = 0, accumulated_deviation_m = 0;
  bool fell = false;
  double fall_time_s = -1, gait_time_s = 0, max_tilt_deg = 0, min_torso_height_m = 0;
  double fitness = 0, sim_time_s = 0, wall_time_s = 0;
  double foot_slip_mps = 0, flight_share = 0;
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

struct EvaluationQuery {
  std::optional<int> generation;
  std::optional<bool> fell;
  std::optional<double> min_fitness;
  std::string order_by = "id";  // id, fitness, speed_mps, distance_m, lateral_deviation_m, generation
  bool descending = false;
  int limit = 100;
  int offset = 0;
};

// The column names of the gene columns, in Table I order.
const std::array<std::string_view, kGenes>& GeneColumns();

class Store {
 public:
  // Opens (creating if needed) and migrates the database. Throws Error(kInternal) when SQLite
  // fails and Error(kFailedPrecondition) when the file is newer than this program.
  static std::unique_ptr<Store> Open(const std::string& path);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  int SchemaVersion() const;
  static int LatestSchemaVersion();
  // Applies migrations up to `version` only (tests of the migration path).
  static std::unique_ptr<Store> OpenAtVersion(const std::string& path, int version);

  std::int64_t CreateExperiment(const std::string& name, const std::string& algorithm,
                                const std::string& config_json, std::int64_t seed,
                                std::int64_t evaluations_total);
  std::optional<ExperimentRow> GetExperiment(std::int64_t id) const;
  // Newest first. Empty status = all.
  std::vector<ExperimentRow> ListExperiments(const std::string& status, int limit, int offset) const;
  std::int64_t CountExperiments(const std::string& status) const;
  // Ids of experiments in any of the given states, oldest first.
  std::vector<std::int64_t> ExperimentsWithStatus(const std::vector<std::string>& statuses) const;
  void SetStatus(std::int64_t id, const std::string& status, const std::string& error = "");

  // Inserts one evaluation in its own transaction. Returns false (and changes nothing) if that
  // (experiment, generation, individual) is already stored: late duplicates are ignored.
  bool InsertEvaluation(const EvaluationRow& row);
  std::vector<EvaluationRow> Evaluations(std::int64_t experiment_id, const EvaluationQuery& q) const;
  std::vector<EvaluationRow> GenerationEvaluations(std::int64_t experiment_id, int generation) const;
  std::int64_t CountEvaluations(std::int64_t experiment_id, const EvaluationQuery& q) const;
  // Evaluations per second among the newest `max_rows` evaluations that were stored within
  // `window_s` of the newest one: (count - 1) / time spanned; 0 with fewer than two.
  double RecentEvaluationRate(std::int64_t experiment_id, double window_s, int max_rows) const;
  std::optional<EvaluationRow> Best(std::int64_t experiment_id) const;
  std::optional<EvaluationRow> GetEvaluation(std::int64_t evaluation_id) const;

  // Inserts or keeps the existing row (idempotent on resume).
  void InsertGeneration(const GenerationRow& row);
  std::vector<GenerationRow> Generations(std::int64_t experiment_id) const;

 private:
  struct Impl;
  explicit Store(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace evogait::store
