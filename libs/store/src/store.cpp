#include "evogait/store/store.h"

#include "evogait/gait/genome.h"

#include <sqlite3.h>

#include <filesystem>
#include <functional>

#include "evogait/common/error.h"
#include "evogait/sim/indicator_table.h"
#include "migrations.h"

namespace evogait::store {
namespace {

// The file a connection has open, for messages.
std::string FileOf(sqlite3* db) {
  const char* f = db ? sqlite3_db_filename(db, "main") : nullptr;
  return f && *f ? f : "(no file)";
}

// The error of a failed SQLite call as ours: busy beyond the busy timeout is kUnavailable (a
// retry later may succeed: the gateway answers 503 with Retry-After), a full disk or a
// read-only file says so and names the file, anything else is kInternal.
[[noreturn]] void FailWith(sqlite3* db, int rc, const std::string& what) {
  // Built with append: GCC 12 reports a false -Wrestrict in long operator+ chains (bug 105329).
  std::string m = "database ";
  m.append(FileOf(db));
  const std::string detail = what + ": " + (db ? sqlite3_errmsg(db) : "no connection");
  ErrorCode code = ErrorCode::kInternal;
  switch (rc & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      code = ErrorCode::kUnavailable;
      m.append(" is busy: another writer held it longer than the busy timeout (").append(detail).append(")");
      break;
    case SQLITE_FULL:
      m.append(": the disk is full (").append(detail).append("); free space, then resume");
      break;
    case SQLITE_READONLY:
      code = ErrorCode::kFailedPrecondition;
      m.append(" is read-only (").append(detail).append("); evogait needs to write it");
      break;
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
      code = ErrorCode::kFailedPrecondition;
      m.append(" is corrupt or not an evogait database (").append(detail).append(")");
      break;
    default:
      m.append(": ").append(detail);
  }
  throw Error(code, m);
}

[[noreturn]] void Fail(sqlite3* db, const std::string& what) {
  FailWith(db, db ? sqlite3_extended_errcode(db) : SQLITE_ERROR, what);
}

// A prepared statement with typed binding and reading.
class Stmt {
 public:
  Stmt(sqlite3* db, std::string_view sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &s_, nullptr) != SQLITE_OK)
      Fail(db, "prepare " + std::string(sql.substr(0, 60)));
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& Bind(int i, std::int64_t v) { return Check(sqlite3_bind_int64(s_, i, v)); }
  Stmt& Bind(int i, int v) { return Check(sqlite3_bind_int64(s_, i, v)); }
  Stmt& Bind(int i, double v) { return Check(sqlite3_bind_double(s_, i, v)); }
  Stmt& Bind(int i, const std::string& v) {
    return Check(sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  // Returns true while there is a row.
  bool Step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    FailWith(db_, rc, "step");
  }
  int StepResult() { return sqlite3_step(s_); }
  std::int64_t Int(int c) const { return sqlite3_column_int64(s_, c); }
  double Real(int c) const { return sqlite3_column_double(s_, c); }
  bool IsNull(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
  std::string Text(int c) const {
    const auto* p = sqlite3_column_text(s_, c);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  }

 private:
  Stmt& Check(int rc) {
    if (rc != SQLITE_OK) Fail(db_, "bind");
    return *this;
  }
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

// The columns of an evaluation row: identity and genes, then one column per indicator (in
// the order of sim::kIndicators), then the bookkeeping columns.
const std::string& EvaluationColumns() {
  static const std::string columns = [] {
    std::string c = "id, experiment_id, generation, individual";
    for (auto g : GeneColumns()) c.append(", ").append(g);
    for (const auto& spec : sim::kIndicators) c.append(", ").append(spec.name);
    c += ", wall_time_s, worker, created_at, COALESCE(conditions, '')";
    return c;
  }();
  return columns;
}

void BindIndicator(Stmt& s, int i, const sim::IndicatorSpec& spec, const sim::TrialResult& r) {
  const double v = spec.get(r);
  switch (spec.kind) {
    case sim::IndicatorKind::kFlag:
      s.Bind(i, v != 0.0 ? 1 : 0);
      break;
    case sim::IndicatorKind::kCount:
      s.Bind(i, static_cast<std::int64_t>(v));
      break;
    case sim::IndicatorKind::kReal:
      s.Bind(i, v);
      break;
  }
}

double ReadIndicator(const Stmt& s, int c, const sim::IndicatorSpec& spec) {
  return spec.kind == sim::IndicatorKind::kReal ? s.Real(c) : static_cast<double>(s.Int(c));
}

EvaluationRow ReadEvaluation(const Stmt& s) {
  EvaluationRow r;
  int c = 0;
  r.id = s.Int(c++);
  r.experiment_id = s.Int(c++);
  r.generation = static_cast<int>(s.Int(c++));
  r.individual = static_cast<int>(s.Int(c++));
  for (std::size_t g = 0; g < kGenes; ++g) r.genes[g] = s.Real(c++);
  for (const auto& spec : sim::kIndicators) spec.set(r.result, ReadIndicator(s, c++, spec));
  r.wall_time_s = s.Real(c++);
  r.worker = s.Text(c++);
  r.created_at = s.Text(c++);
  r.conditions_json = s.Text(c++);
  return r;
}

// The counters (evaluations_done, generations_done, best_fitness) are kept by triggers
// (migration 0006), so reading an experiment does not scan its evaluations.
constexpr std::string_view kExperimentSelect =
    "SELECT e.id, e.name, e.algorithm, e.config, e.seed, e.status, COALESCE(e.error, ''), "
    "e.evaluations_total, e.evaluations_done, e.best_fitness, "
    "e.created_at, COALESCE(e.started_at, ''), COALESCE(e.finished_at, ''), e.generations_done "
    "FROM experiments e ";

ExperimentRow ReadExperiment(const Stmt& s) {
  ExperimentRow r;
  r.id = s.Int(0);
  r.name = s.Text(1);
  r.algorithm = s.Text(2);
  r.config_json = s.Text(3);
  r.seed = s.Int(4);
  r.status = ExperimentStatusFromString(s.Text(5)).value_or(ExperimentStatus::kFailed);
  r.error = s.Text(6);
  r.evaluations_total = s.Int(7);
  r.evaluations_done = s.Int(8);
  if (!s.IsNull(9)) r.best_fitness = s.Real(9);
  r.created_at = s.Text(10);
  r.started_at = s.Text(11);
  r.finished_at = s.Text(12);
  r.generations_done = s.Int(13);
  return r;
}


std::string OrderColumn(const std::string& c) {
  for (auto ok : SortColumns())
    if (c == ok) return c;
  ThrowInvalid("order_by: unknown column \"" + c + "\"");
}

}  // namespace

// The genes' columns are named as the genes are declared (gait::GeneSpecs); the migrations
// create them, and a test checks the two agree.
static_assert(kGenes == gait::kGeneCount, "a stored row holds every gene");

const std::array<std::string_view, kGenes>& GeneColumns() {
  static const std::array<std::string_view, kGenes> c = [] {
    std::array<std::string_view, kGenes> out{};
    for (std::size_t i = 0; i < kGenes; ++i) out[i] = gait::GeneSpecs()[i].key;
    return out;
  }();
  return c;
}

std::string_view ToString(ExperimentStatus s) {
  switch (s) {
    case ExperimentStatus::kQueued:
      return "queued";
    case ExperimentStatus::kRunning:
      return "running";
    case ExperimentStatus::kCompleted:
      return "completed";
    case ExperimentStatus::kCancelled:
      return "cancelled";
    case ExperimentStatus::kFailed:
      return "failed";
  }
  return "failed";
}

std::optional<ExperimentStatus> ExperimentStatusFromString(std::string_view text) {
  for (ExperimentStatus s : kExperimentStatuses)
    if (ToString(s) == text) return s;
  return std::nullopt;
}

bool IsFinal(ExperimentStatus s) {
  return s == ExperimentStatus::kCompleted || s == ExperimentStatus::kCancelled || s == ExperimentStatus::kFailed;
}

const std::vector<std::string_view>& SortColumns() {
  static const std::vector<std::string_view> columns = [] {
    std::vector<std::string_view> c = {"id", "generation", "individual", "wall_time_s"};
    for (const auto& spec : sim::kIndicators) c.push_back(spec.name);
    return c;
  }();
  return columns;
}

struct Store::Impl {
  sqlite3* db = nullptr;
  ~Impl() { sqlite3_close(db); }
  void Exec(const std::string& sql) {
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) FailWith(db, rc, sql.substr(0, 40));
  }
  int UserVersion() {
    Stmt s(db, "PRAGMA user_version");
    s.Step();
    return static_cast<int>(s.Int(0));
  }
  // Runs f inside BEGIN IMMEDIATE ... COMMIT, rolling back on any exception.
  template <typename F>
  auto Transaction(F&& f) {
    Exec("BEGIN IMMEDIATE");
    try {
      if constexpr (std::is_void_v<decltype(f())>) {
        f();
        Exec("COMMIT");
      } else {
        auto r = f();
        Exec("COMMIT");
        return r;
      }
    } catch (...) {
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
};

Store::Store(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Store::~Store() = default;

int Store::LatestSchemaVersion() { return Migrations().empty() ? 0 : Migrations().back().version; }

std::unique_ptr<Store> Store::Open(const std::string& path, const OpenOptions& options) {
  return OpenAtVersion(path, LatestSchemaVersion(), options);
}

std::unique_ptr<Store> Store::OpenAtVersion(const std::string& path, int version, const OpenOptions& options) {
  if (!(options.busy_timeout_s >= 0 && options.busy_timeout_s <= 3600))
    ThrowInvalid("database: busy_timeout_s must be in [0, 3600]");
  auto impl = std::make_unique<Impl>();
  const int flags = options.read_only ? SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX
                                      : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(path.c_str(), &impl->db, flags, nullptr) != SQLITE_OK) {
    throw Error(options.read_only ? ErrorCode::kNotFound : ErrorCode::kInternal,
                "database " + path + ": cannot open: " + sqlite3_errmsg(impl->db));
  }
  sqlite3_busy_timeout(impl->db, static_cast<int>(options.busy_timeout_s * 1000));
  // SQLite opens a file it may not write read-only without a word; say so now, naming the
  // file, rather than at the first write.
  if (!options.read_only && sqlite3_db_readonly(impl->db, "main") == 1)
    throw Error(ErrorCode::kFailedPrecondition,
                "database " + path + " is read-only (its file or folder is not writable); evogait needs to write it");
  // The first read proves it is a database at all: a corrupt or foreign file is named here.
  try {
    impl->UserVersion();
  } catch (const Error& e) {
    throw Error(e.code() == ErrorCode::kInternal ? ErrorCode::kFailedPrecondition : e.code(),
                "database " + path + ": cannot read it: " + e.what());
  }
  if (options.read_only) return std::unique_ptr<Store>(new Store(std::move(impl)));
  impl->Exec("PRAGMA journal_mode=WAL");
  impl->Exec(options.synchronous_full ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
  impl->Exec("PRAGMA foreign_keys=ON");
  const int current = impl->UserVersion();
  if (current > LatestSchemaVersion()) {
    throw Error(ErrorCode::kFailedPrecondition,
                "database " + path + ": schema version " + std::to_string(current) +
                    " is newer than this program's " + std::to_string(LatestSchemaVersion()));
  }
  // Migrations run with foreign keys off, as SQLite prescribes for rebuilding a table (0009):
  // dropping a referenced table would otherwise cascade. They are checked before they return.
  bool migrated = false;
  for (const Migration& m : Migrations()) {
    if (m.version <= current || m.version > version) continue;
    if (!migrated) impl->Exec("PRAGMA foreign_keys=OFF");
    migrated = true;
    impl->Transaction([&] {
      // Another process may have migrated between our read and the lock.
      if (impl->UserVersion() >= m.version) return;
      impl->Exec(std::string(m.sql));
      Stmt check(impl->db, "PRAGMA foreign_key_check");
      if (check.Step()) throw Error(ErrorCode::kInternal, "database " + path + ": migration " + std::string(m.file) +
                                                             " broke a foreign key");
      impl->Exec("PRAGMA user_version = " + std::to_string(m.version));
    });
  }
  if (migrated) impl->Exec("PRAGMA foreign_keys=ON");
  return std::unique_ptr<Store>(new Store(std::move(impl)));
}

int Store::SchemaVersion() const { return impl_->UserVersion(); }

std::string Store::IntegrityCheck() const {
  Stmt s(impl_->db, "PRAGMA integrity_check");
  std::string out;
  while (s.Step()) {
    if (!out.empty()) out += '\n';
    out += s.Text(0);
  }
  return out;
}

int Store::Backup(const std::string& path) const {
  std::error_code ec;
  if (std::filesystem::exists(path, ec))
    throw Error(ErrorCode::kFailedPrecondition, "backup: " + path + " exists already; give a new file");
  const std::string partial = path + ".partial";
  std::filesystem::remove(partial, ec);
  sqlite3* dest = nullptr;
  if (sqlite3_open_v2(partial.c_str(), &dest, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string message = sqlite3_errmsg(dest);
    sqlite3_close(dest);
    throw Error(ErrorCode::kInternal, "backup: cannot create " + partial + ": " + message);
  }
  sqlite3_busy_timeout(dest, 10000);
  sqlite3_backup* b = sqlite3_backup_init(dest, "main", impl_->db, "main");
  if (!b) {
    const std::string message = sqlite3_errmsg(dest);
    sqlite3_close(dest);
    std::filesystem::remove(partial, ec);
    throw Error(ErrorCode::kInternal, "backup: " + message);
  }
  int rc;
  // -1: every page in one step, one read transaction on the source.
  while ((rc = sqlite3_backup_step(b, -1)) == SQLITE_BUSY || rc == SQLITE_LOCKED) sqlite3_sleep(50);
  const int pages = sqlite3_backup_pagecount(b);
  sqlite3_backup_finish(b);
  const int final_rc = rc == SQLITE_DONE ? sqlite3_errcode(dest) : rc;
  const std::string message = sqlite3_errmsg(dest);
  sqlite3_close(dest);
  if (rc != SQLITE_DONE || final_rc != SQLITE_OK) {
    std::filesystem::remove(partial, ec);
    FailWith(nullptr, rc, "backup to " + path + ": " + message);
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) throw Error(ErrorCode::kInternal, "backup: cannot rename " + partial + " to " + path + ": " + ec.message());
  return pages;
}

std::int64_t Store::CreateExperiment(const std::string& name, const std::string& algorithm,
                                     const std::string& config_json, std::int64_t seed,
                                     std::int64_t evaluations_total) {
  Stmt s(impl_->db,
         "INSERT INTO experiments (name, algorithm, config, seed, evaluations_total) VALUES (?, ?, ?, ?, ?)");
  s.Bind(1, name).Bind(2, algorithm).Bind(3, config_json).Bind(4, seed).Bind(5, evaluations_total);
  s.Step();
  return sqlite3_last_insert_rowid(impl_->db);
}

std::optional<ExperimentRow> Store::GetExperiment(std::int64_t id) const {
  Stmt s(impl_->db, std::string(kExperimentSelect) + "WHERE e.id = ?");
  s.Bind(1, id);
  if (!s.Step()) return std::nullopt;
  return ReadExperiment(s);
}

std::vector<ExperimentRow> Store::ListExperiments(std::optional<ExperimentStatus> status, int limit,
                                                  int offset) const {
  Stmt s(impl_->db, std::string(kExperimentSelect) +
                        (status ? "WHERE e.status = ?1 " : "") + "ORDER BY e.id DESC LIMIT ?2 OFFSET ?3");
  if (status) s.Bind(1, std::string(ToString(*status)));
  s.Bind(2, limit).Bind(3, offset);
  std::vector<ExperimentRow> out;
  while (s.Step()) out.push_back(ReadExperiment(s));
  return out;
}

std::int64_t Store::CountExperiments(std::optional<ExperimentStatus> status) const {
  Stmt s(impl_->db, status ? "SELECT COUNT(*) FROM experiments WHERE status = ?1" : "SELECT COUNT(*) FROM experiments");
  if (status) s.Bind(1, std::string(ToString(*status)));
  s.Step();
  return s.Int(0);
}

std::map<ExperimentStatus, std::int64_t> Store::CountExperimentsByStatus() const {
  Stmt s(impl_->db, "SELECT status, COUNT(*) FROM experiments GROUP BY status");
  std::map<ExperimentStatus, std::int64_t> out;
  while (s.Step())
    if (auto status = ExperimentStatusFromString(s.Text(0))) out[*status] = s.Int(1);
  return out;
}

std::int64_t Store::CountAllEvaluations() const {
  Stmt s(impl_->db, "SELECT COUNT(*) FROM evaluations");
  s.Step();
  return s.Int(0);
}

std::vector<std::int64_t> Store::ExperimentsWithStatus(const std::vector<ExperimentStatus>& statuses) const {
  std::vector<std::int64_t> out;
  if (statuses.empty()) return out;
  std::string in = "?";
  for (std::size_t i = 1; i < statuses.size(); ++i) in += ", ?";
  Stmt s(impl_->db, "SELECT id FROM experiments WHERE status IN (" + in + ") ORDER BY id");
  for (std::size_t i = 0; i < statuses.size(); ++i) s.Bind(static_cast<int>(i) + 1, std::string(ToString(statuses[i])));
  while (s.Step()) out.push_back(s.Int(0));
  return out;
}

bool Store::Transition(std::int64_t id, std::initializer_list<ExperimentStatus> from, ExperimentStatus to,
                       const std::string& error) {
  std::string in;
  for (std::size_t i = 0; i < from.size(); ++i) in += (i ? ", ?" : "?") + std::to_string(4 + i);
  Stmt s(impl_->db,
         "UPDATE experiments SET status = ?1, error = NULLIF(?2, ''), "
         "started_at = CASE WHEN ?1 = 'running' AND started_at IS NULL "
         "THEN strftime('%Y-%m-%dT%H:%M:%fZ', 'now') ELSE started_at END, "
         "finished_at = CASE WHEN ?1 IN ('completed', 'cancelled', 'failed') "
         "THEN strftime('%Y-%m-%dT%H:%M:%fZ', 'now') ELSE NULL END "
         "WHERE id = ?3 AND status IN (" + in + ")");
  s.Bind(1, std::string(ToString(to))).Bind(2, error).Bind(3, id);
  int i = 4;
  for (ExperimentStatus f : from) s.Bind(i++, std::string(ToString(f)));
  s.Step();
  if (sqlite3_changes(impl_->db) > 0) return true;
  if (!GetExperiment(id)) throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(id) + " does not exist");
  return false;
}

bool Store::DeleteExperiment(std::int64_t id, std::initializer_list<ExperimentStatus> from) {
  std::string in;
  for (std::size_t i = 0; i < from.size(); ++i) in.append(i ? ", ?" : "?").append(std::to_string(2 + i));
  Stmt s(impl_->db, "DELETE FROM experiments WHERE id = ?1 AND status IN (" + in + ")");
  s.Bind(1, id);
  int i = 2;
  for (ExperimentStatus f : from) s.Bind(i++, std::string(ToString(f)));
  s.Step();
  if (sqlite3_changes(impl_->db) > 0) return true;
  if (!GetExperiment(id)) throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(id) + " does not exist");
  return false;
}

namespace {
// Now in Unix seconds, with SQLite's millisecond clock.
constexpr std::string_view kNowS = "((julianday('now') - 2440587.5) * 86400.0)";
}  // namespace

bool Store::AcquireLease(std::int64_t id, const std::string& owner, double ttl_s,
                         const std::string& dead_owner) {
  if (!(ttl_s > 0)) ThrowInvalid("lease: the lease time must be positive");
  // An upsert whose update applies only to the owner's own lease or an expired one; the
  // SELECT's WHERE leaves experiments that do not exist out (the "WHERE" before ON CONFLICT
  // is SQLite's prescribed way to parse such an upsert).
  const std::string now(kNowS);
  Stmt s(impl_->db,
         "INSERT INTO experiment_leases (experiment_id, owner, acquired_at, heartbeat_at, expires_at) "
         "SELECT ?1, ?2, " + now + ", " + now + ", " + now + " + ?3 "
         "WHERE EXISTS (SELECT 1 FROM experiments WHERE id = ?1) "
         "ON CONFLICT (experiment_id) DO UPDATE SET "
         "acquired_at = CASE WHEN owner = excluded.owner THEN acquired_at ELSE excluded.acquired_at END, "
         "owner = excluded.owner, heartbeat_at = excluded.heartbeat_at, expires_at = excluded.expires_at "
         "WHERE owner = excluded.owner OR expires_at < excluded.heartbeat_at OR (?4 <> '' AND owner = ?4)");
  s.Bind(1, id).Bind(2, owner).Bind(3, ttl_s).Bind(4, dead_owner);
  s.Step();
  return sqlite3_changes(impl_->db) > 0;
}

bool Store::ReleaseLease(std::int64_t id, const std::string& owner) {
  Stmt s(impl_->db, "DELETE FROM experiment_leases WHERE experiment_id = ?1 AND owner = ?2");
  s.Bind(1, id).Bind(2, owner);
  s.Step();
  return sqlite3_changes(impl_->db) > 0;
}

std::optional<LeaseRow> Store::GetLease(std::int64_t id) const {
  Stmt s(impl_->db,
         "SELECT experiment_id, owner, acquired_at, heartbeat_at, expires_at FROM experiment_leases "
         "WHERE experiment_id = ?1");
  s.Bind(1, id);
  if (!s.Step()) return std::nullopt;
  LeaseRow r;
  r.experiment_id = s.Int(0);
  r.owner = s.Text(1);
  r.acquired_at_s = s.Real(2);
  r.heartbeat_at_s = s.Real(3);
  r.expires_at_s = s.Real(4);
  return r;
}

bool Store::InsertEvaluation(const EvaluationRow& r) {
  static const std::string sql = [] {
    std::string columns = "experiment_id, generation, individual";
    std::string values = "?, ?, ?";
    for (auto g : GeneColumns()) {
      columns.append(", ").append(g);
      values += ", ?";
    }
    for (const auto& spec : sim::kIndicators) {
      columns.append(", ").append(spec.name);
      values += ", ?";
    }
    columns += ", wall_time_s, worker, conditions";
    values += ", ?, ?, NULLIF(?, '')";
    return "INSERT OR IGNORE INTO evaluations (" + columns + ") VALUES (" + values + ")";
  }();
  Stmt s(impl_->db, sql);
  int i = 1;
  s.Bind(i++, r.experiment_id);
  s.Bind(i++, r.generation);
  s.Bind(i++, r.individual);
  for (double g : r.genes) s.Bind(i++, g);
  for (const auto& spec : sim::kIndicators) BindIndicator(s, i++, spec, r.result);
  s.Bind(i++, r.wall_time_s);
  s.Bind(i++, r.worker);
  s.Bind(i++, r.conditions_json);
  const int rc = s.StepResult();
  if (rc != SQLITE_DONE) FailWith(impl_->db, rc, "insert evaluation");
  return sqlite3_changes(impl_->db) > 0;
}

namespace {

// WHERE clause with only the filters the query sets, so SQLite can use the indexes
// (an "?n IS NULL OR column = ?n" pattern would defeat them).
std::string Where(const EvaluationQuery& q) {
  std::string w = " WHERE experiment_id = ?1";
  if (q.generation) w += " AND generation = ?2";
  if (q.fell) w += " AND fell = ?3";
  if (q.min_fitness) w += " AND fitness >= ?4";
  return w;
}

void BindFilters(Stmt& s, std::int64_t experiment_id, const EvaluationQuery& q) {
  s.Bind(1, experiment_id);
  if (q.generation) s.Bind(2, *q.generation);
  if (q.fell) s.Bind(3, *q.fell ? 1 : 0);
  if (q.min_fitness) s.Bind(4, *q.min_fitness);
}

}  // namespace

std::vector<EvaluationRow> Store::Evaluations(std::int64_t experiment_id, const EvaluationQuery& q) const {
  const std::string order = OrderColumn(q.order_by);
  Stmt s(impl_->db, "SELECT " + EvaluationColumns() + " FROM evaluations" + Where(q) + " ORDER BY " +
                        order + (q.descending ? " DESC" : " ASC") + (order == "id" ? "" : ", id ASC") +
                        " LIMIT ?5 OFFSET ?6");
  BindFilters(s, experiment_id, q);
  s.Bind(5, q.limit).Bind(6, q.offset);
  std::vector<EvaluationRow> out;
  while (s.Step()) out.push_back(ReadEvaluation(s));
  return out;
}

std::vector<EvaluationRow> Store::EvaluationsEvery(std::int64_t experiment_id, std::int64_t step) const {
  if (step < 1) ThrowInvalid("evaluations: step must be at least 1");
  const std::string cols = EvaluationColumns();
  Stmt s(impl_->db, "SELECT " + cols +
                        " FROM (SELECT *, ROW_NUMBER() OVER (ORDER BY id) - 1 AS rn FROM evaluations WHERE experiment_id = ?1) "
                        "WHERE rn % ?2 = 0 ORDER BY id");
  s.Bind(1, experiment_id).Bind(2, step);
  std::vector<EvaluationRow> out;
  while (s.Step()) out.push_back(ReadEvaluation(s));
  return out;
}

std::int64_t Store::CountEvaluations(std::int64_t experiment_id, const EvaluationQuery& q) const {
  Stmt s(impl_->db, "SELECT COUNT(*) FROM evaluations" + Where(q));
  BindFilters(s, experiment_id, q);
  s.Step();
  return s.Int(0);
}

double Store::RecentEvaluationRate(std::int64_t experiment_id, double window_s, int max_rows) const {
  Stmt s(impl_->db,
         "WITH recent AS (SELECT julianday(created_at) * 86400.0 AS t FROM evaluations "
         "WHERE experiment_id = ?1 ORDER BY id DESC LIMIT ?2) "
         "SELECT COUNT(*), MIN(t), MAX(t) FROM recent WHERE t >= (SELECT MAX(t) FROM recent) - ?3");
  s.Bind(1, experiment_id).Bind(2, max_rows).Bind(3, window_s);
  if (!s.Step() || s.Int(0) < 2) return 0.0;
  const double span = s.Real(2) - s.Real(1);
  return span > 0 ? static_cast<double>(s.Int(0) - 1) / span : 0.0;
}

std::vector<EvaluationRow> Store::GenerationEvaluations(std::int64_t experiment_id, int generation) const {
  Stmt s(impl_->db, "SELECT " + EvaluationColumns() +
                        " FROM evaluations WHERE experiment_id = ? AND generation = ? ORDER BY individual");
  s.Bind(1, experiment_id).Bind(2, generation);
  std::vector<EvaluationRow> out;
  while (s.Step()) out.push_back(ReadEvaluation(s));
  return out;
}

std::optional<EvaluationRow> Store::Best(std::int64_t experiment_id) const {
  Stmt s(impl_->db, "SELECT " + EvaluationColumns() +
                        " FROM evaluations WHERE experiment_id = ? ORDER BY fitness DESC, id ASC LIMIT 1");
  s.Bind(1, experiment_id);
  if (!s.Step()) return std::nullopt;
  return ReadEvaluation(s);
}

std::optional<EvaluationRow> Store::GetEvaluation(std::int64_t evaluation_id) const {
  Stmt s(impl_->db, "SELECT " + EvaluationColumns() + " FROM evaluations WHERE id = ?");
  s.Bind(1, evaluation_id);
  if (!s.Step()) return std::nullopt;
  return ReadEvaluation(s);
}

std::int64_t Store::InsertCrosscheck(const CrosscheckRow& r) {
  if (!GetEvaluation(r.evaluation_id))
    throw Error(ErrorCode::kNotFound, "evaluation " + std::to_string(r.evaluation_id) + " does not exist");
  Stmt s(impl_->db, "INSERT INTO crosschecks (evaluation_id, bullet, mujoco, agreement) VALUES (?, ?, ?, ?)");
  s.Bind(1, r.evaluation_id).Bind(2, r.bullet_json).Bind(3, r.mujoco_json).Bind(4, r.agreement_json);
  s.Step();
  return sqlite3_last_insert_rowid(impl_->db);
}

std::vector<CrosscheckRow> Store::Crosschecks(std::int64_t evaluation_id) const {
  Stmt s(impl_->db,
         "SELECT id, evaluation_id, bullet, mujoco, agreement, created_at FROM crosschecks WHERE evaluation_id = ? "
         "ORDER BY id");
  s.Bind(1, evaluation_id);
  std::vector<CrosscheckRow> out;
  while (s.Step()) out.push_back({s.Int(0), s.Int(1), s.Text(2), s.Text(3), s.Text(4), s.Text(5)});
  return out;
}

void Store::InsertGeneration(const GenerationRow& r) {
  Stmt s(impl_->db,
         "INSERT OR IGNORE INTO generations (experiment_id, generation, best_fitness, mean_fitness, "
         "worst_fitness, diversity, evaluations) VALUES (?, ?, ?, ?, ?, ?, ?)");
  s.Bind(1, r.experiment_id).Bind(2, r.generation).Bind(3, r.best_fitness).Bind(4, r.mean_fitness);
  s.Bind(5, r.worst_fitness).Bind(6, r.diversity).Bind(7, r.evaluations);
  s.Step();
}

std::vector<GenerationRow> Store::Generations(std::int64_t experiment_id) const {
  Stmt s(impl_->db,
         "SELECT experiment_id, generation, best_fitness, mean_fitness, worst_fitness, diversity, "
         "evaluations, finished_at FROM generations WHERE experiment_id = ? ORDER BY generation");
  s.Bind(1, experiment_id);
  std::vector<GenerationRow> out;
  while (s.Step()) {
    GenerationRow r;
    r.experiment_id = s.Int(0);
    r.generation = static_cast<int>(s.Int(1));
    r.best_fitness = s.Real(2);
    r.mean_fitness = s.Real(3);
    r.worst_fitness = s.Real(4);
    r.diversity = s.Real(5);
    r.evaluations = static_cast<int>(s.Int(6));
    r.finished_at = s.Text(7);
    out.push_back(r);
  }
  return out;
}

void Store::InsertParetoFront(const ParetoRow& r) {
  Stmt s(impl_->db,
         "INSERT OR IGNORE INTO pareto_fronts (experiment_id, generation, hypervolume, members) VALUES (?, ?, ?, ?)");
  s.Bind(1, r.experiment_id).Bind(2, r.generation).Bind(3, r.hypervolume).Bind(4, r.members_json);
  s.Step();
}

std::vector<ParetoRow> Store::ParetoFronts(std::int64_t experiment_id) const {
  Stmt s(impl_->db,
         "SELECT experiment_id, generation, hypervolume, members FROM pareto_fronts WHERE experiment_id = ? "
         "ORDER BY generation");
  s.Bind(1, experiment_id);
  std::vector<ParetoRow> out;
  while (s.Step()) out.push_back({s.Int(0), static_cast<int>(s.Int(1)), s.Real(2), s.Text(3)});
  return out;
}

}  // namespace evogait::store
