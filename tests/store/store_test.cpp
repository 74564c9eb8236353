#include "evogait/store/store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/indicator_table.h"
#include "temp_dir.h"

namespace evogait::store {
namespace {

EvaluationRow Eval(std::int64_t exp, int gen, int ind, double fitness) {
  EvaluationRow r;
  r.experiment_id = exp;
  r.generation = gen;
  r.individual = ind;
  for (std::size_t g = 0; g < kGenes; ++g) r.genes[g] = 0.1 * static_cast<double>(g) + 1.0 / 3.0;
  r.result.fitness = fitness;
  r.result.indicators.distance_m = fitness * 10;
  r.result.indicators.fell = fitness == 0.0;
  r.worker = "test";
  return r;
}

// Reads one integer with the plain sqlite3 API, independently of Store.
std::int64_t QueryInt(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr);
  std::int64_t v = -1;
  if (sqlite3_step(s) == SQLITE_ROW) v = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return v;
}

}  // namespace

// A new file is migrated to the latest version, in WAL mode, with the three tables.
TEST(Store, MigratesFromEmpty) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  auto store = Store::Open(path);
  EXPECT_EQ(store->SchemaVersion(), Store::LatestSchemaVersion());
  EXPECT_GE(Store::LatestSchemaVersion(), 2);
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM sqlite_master WHERE type='table' AND name IN "
                           "('experiments','generations','evaluations')"),
            3);
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM pragma_journal_mode WHERE journal_mode='wal'"), 1);
}

// The migrations give the evaluations table one column per declared gene, under its name, and
// the store names its gene columns after the same declaration.
TEST(Store, HasAColumnPerDeclaredGene) {
  TempDir dir;
  const auto path = dir.File("g.sqlite");
  auto store = Store::Open(path);
  ASSERT_EQ(GeneColumns().size(), evogait::gait::GeneSpecs().size());
  for (std::size_t i = 0; i < GeneColumns().size(); ++i) {
    const std::string name(evogait::gait::GeneSpecs()[i].key);
    EXPECT_EQ(GeneColumns()[i], name);
    EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM pragma_table_info('evaluations') WHERE name = '" + name +
                                 "' AND type = 'REAL' AND \"notnull\" = 1"),
              1)
        << name;
  }
}

// A database left at every earlier version migrates to the latest and keeps its rows.
TEST(Store, MigratesFromEveryEarlierVersion) {
  for (int v = 1; v < Store::LatestSchemaVersion(); ++v) {
    TempDir dir;
    const auto path = dir.File("old.sqlite");
    std::int64_t id = 0;
    {
      auto old = Store::OpenAtVersion(path, v);
      EXPECT_EQ(old->SchemaVersion(), v);
      id = old->CreateExperiment("old", "ga", "{}", 1, 4);
    }
    // A row written with the version-1 columns only, as a program of that version would.
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    ASSERT_EQ(sqlite3_exec(db,
                           ("INSERT INTO evaluations (experiment_id, generation, individual, frequency_hz, "
                            "hip_pitch_amplitude_deg, hip_pitch_offset_deg, knee_pitch_amplitude_deg, "
                            "knee_pitch_phase_rad, knee_pitch_offset_deg, ankle_pitch_amplitude_deg, "
                            "ankle_pitch_phase_rad, ankle_pitch_offset_deg, swing_amplitude, distance_m, speed_mps, "
                            "lateral_deviation_m, accumulated_deviation_m, fell, fall_time_s, gait_time_s, "
                            "max_tilt_deg, min_torso_height_m, fitness, sim_time_s, wall_time_s, worker) VALUES (" +
                            std::to_string(id) + ", 0, 0, 1, 0, -20, 0, 0, 40, 0, 0, -20, 0, 0.1, 0.01, 0, 0, 0, -1, 10, 1, 0.3, 0.5, 11, 0.2, 'old')")
                               .c_str(),
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
    auto store = Store::Open(path);
    EXPECT_EQ(store->SchemaVersion(), Store::LatestSchemaVersion());
    EXPECT_EQ(store->GetExperiment(id)->evaluations_done, 1);
    EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM sqlite_master WHERE name='evaluations_by_fitness'"), 1);
    const auto row = store->Best(id);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->result.fitness, 0.5);
    EXPECT_EQ(row->result.indicators.foot_slip_mps, 0.0);  // columns added later default sensibly
    EXPECT_EQ(row->result.physics_steps, 0);
    EXPECT_TRUE(row->conditions_json.empty());
    // The rebuilt experiments table (0009) takes the new algorithm, and its counters still move.
    const auto multi = store->CreateExperiment("multi", "nsga2", "{}", 1, 4);
    EvaluationRow e;
    e.experiment_id = multi;
    e.result.fitness = 0.25;
    EXPECT_TRUE(store->InsertEvaluation(e));
    EXPECT_EQ(store->GetExperiment(multi)->evaluations_done, 1);
    EXPECT_EQ(store->GetExperiment(id)->evaluations_done, 1);
  }
}

// Experiments stored before the servo's response time became 2 ms by default get the one-step
// law they ran on written into their configuration (0010); a configuration that names a
// response time, a constraint-servo one and one without servo options keep theirs.
TEST(Store, StoredExplicitServoExperimentsKeepTheirOneStepLaw) {
  TempDir dir;
  const auto path = dir.File("old.sqlite");
  std::int64_t before = 0, named = 0, rows = 0, bare = 0;
  {
    auto old = Store::OpenAtVersion(path, 9);
    before = old->CreateExperiment(
        "before", "ga", R"({"trial":{"servo":{"mode":"explicit","armature_kg_m2":0.02}}})", 1, 4);
    named = old->CreateExperiment(
        "named", "ga", R"({"trial":{"servo":{"mode":"explicit","velocity_response_s":0.004}}})", 1,
        4);
    rows =
        old->CreateExperiment("rows", "ga", R"({"trial":{"servo":{"mode":"constraint"}}})", 1, 4);
    bare = old->CreateExperiment("bare", "ga", "{}", 1, 4);
  }
  Store::Open(path);
  auto response = [&](std::int64_t id, const std::string& test) {
    return QueryInt(
        path, "SELECT COUNT(*) FROM experiments WHERE id = " + std::to_string(id) + " AND " + test);
  };
  const std::string field = "json_extract(config, '$.trial.servo.velocity_response_s')";
  EXPECT_EQ(response(before, field + " = 0"), 1);
  EXPECT_EQ(response(before, "json_extract(config, '$.trial.servo.armature_kg_m2') = 0.02"), 1);
  EXPECT_EQ(response(named, field + " = 0.004"), 1);
  EXPECT_EQ(response(rows, field + " IS NULL"), 1);
  EXPECT_EQ(response(bare, "config = '{}'"), 1);
}

// Opening twice is a no-op for the schema; a newer file is refused.
TEST(Store, ReopenAndNewerSchema) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  Store::Open(path);
  EXPECT_EQ(Store::Open(path)->SchemaVersion(), Store::LatestSchemaVersion());
  { Store::Open(path); }
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  try {
    Store::Open(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFailedPrecondition);
  }
}

// Experiments: create, read back, status transitions with timestamps, listing by status.
TEST(Store, ExperimentLifecycle) {
  TempDir dir;
  auto store = Store::Open(dir.File("a.sqlite"));
  const auto a = store->CreateExperiment("first", "ga", R"({"x":1})", 7, 40);
  const auto b = store->CreateExperiment("second", "cmaes", "{}", 8, 10);
  auto row = store->GetExperiment(a);
  ASSERT_TRUE(row);
  EXPECT_EQ(row->name, "first");
  EXPECT_EQ(row->status, ExperimentStatus::kQueued);
  EXPECT_EQ(row->config_json, R"({"x":1})");
  EXPECT_FALSE(row->best_fitness);
  EXPECT_TRUE(store->Transition(a, {ExperimentStatus::kQueued}, ExperimentStatus::kRunning));
  EXPECT_FALSE(store->GetExperiment(a)->started_at.empty());
  EXPECT_TRUE(store->Transition(a, {ExperimentStatus::kRunning}, ExperimentStatus::kFailed, "boom"));
  row = store->GetExperiment(a);
  EXPECT_EQ(row->error, "boom");
  EXPECT_FALSE(row->finished_at.empty());
  EXPECT_EQ(store->ListExperiments(std::nullopt, 10, 0).front().id, b);
  EXPECT_EQ(store->ListExperiments(ExperimentStatus::kFailed, 10, 0).size(), 1u);
  EXPECT_EQ(store->CountExperiments(ExperimentStatus::kQueued), 1);
  EXPECT_EQ(store->CountExperimentsByStatus(),
            (std::map<ExperimentStatus, std::int64_t>{{ExperimentStatus::kQueued, 1}, {ExperimentStatus::kFailed, 1}}));
  EXPECT_EQ(store->ExperimentsWithStatus({ExperimentStatus::kQueued, ExperimentStatus::kFailed}),
            (std::vector<std::int64_t>{a, b}));
  // A guarded transition from a state the experiment is not in changes nothing.
  EXPECT_FALSE(store->Transition(a, {ExperimentStatus::kRunning}, ExperimentStatus::kCompleted));
  EXPECT_EQ(store->GetExperiment(a)->status, ExperimentStatus::kFailed);
  // Resuming a failed experiment clears its error and finish time.
  EXPECT_TRUE(store->Transition(a, {ExperimentStatus::kFailed}, ExperimentStatus::kRunning));
  EXPECT_TRUE(store->GetExperiment(a)->error.empty());
  EXPECT_TRUE(store->GetExperiment(a)->finished_at.empty());
  EXPECT_THROW(store->Transition(999, {ExperimentStatus::kQueued}, ExperimentStatus::kRunning), Error);
  EXPECT_FALSE(store->GetExperiment(999));
}

// Each (experiment, generation, individual) is stored once; a duplicate changes nothing.
TEST(Store, EvaluationsAreStoredExactlyOnce) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  auto store = Store::Open(path);
  const auto id = store->CreateExperiment("e", "ga", "{}", 1, 4);
  EXPECT_TRUE(store->InsertEvaluation(Eval(id, 0, 0, 0.25)));
  EvaluationRow dup = Eval(id, 0, 0, 0.99);
  EXPECT_FALSE(store->InsertEvaluation(dup));
  EXPECT_TRUE(store->InsertEvaluation(Eval(id, 0, 1, 0.5)));
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM evaluations"), 2);
  const auto gen = store->GenerationEvaluations(id, 0);
  ASSERT_EQ(gen.size(), 2u);
  EXPECT_EQ(gen[0].result.fitness, 0.25);
  EXPECT_EQ(gen[0].genes[3], 0.1 * 3 + 1.0 / 3.0);  // full double precision
  EXPECT_EQ(store->Best(id)->individual, 1);
  // The counters kept by triggers agree with the rows: the ignored duplicate is not counted.
  EXPECT_EQ(*store->GetExperiment(id)->best_fitness, 0.5);
  EXPECT_EQ(store->GetExperiment(id)->evaluations_done, QueryInt(path, "SELECT COUNT(*) FROM evaluations"));
  EXPECT_EQ(store->GetExperiment(id)->generations_done, 0);
  store->InsertGeneration({id, 0, 0.5, 0.4, 0.25, 0.1, 2, ""});
  store->InsertGeneration({id, 0, 0.5, 0.4, 0.25, 0.1, 2, ""});
  EXPECT_EQ(store->GetExperiment(id)->generations_done, 1);
}

// Deleting an experiment takes all its rows and leaves the others; a running one is kept.
TEST(Store, DeleteExperimentTakesAllItsRows) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  auto store = Store::Open(path);
  const auto a = store->CreateExperiment("a", "ga", "{}", 1, 4);
  const auto b = store->CreateExperiment("b", "ga", "{}", 1, 4);
  for (auto id : {a, b}) {
    store->InsertEvaluation(Eval(id, 0, 0, 0.25));
    store->InsertEvaluation(Eval(id, 0, 1, 0.5));
    store->InsertGeneration({id, 0, 0.5, 0.4, 0.25, 0.1, 2, ""});
  }
  CrosscheckRow c;
  c.evaluation_id = store->Best(a)->id;
  c.bullet_json = c.mujoco_json = c.agreement_json = "{}";
  store->InsertCrosscheck(c);
  ASSERT_TRUE(store->Transition(a, {ExperimentStatus::kQueued}, ExperimentStatus::kRunning));
  EXPECT_FALSE(store->DeleteExperiment(a, {ExperimentStatus::kCompleted, ExperimentStatus::kFailed}));
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM evaluations"), 4);
  ASSERT_TRUE(store->Transition(a, {ExperimentStatus::kRunning}, ExperimentStatus::kFailed, "x"));
  EXPECT_TRUE(store->DeleteExperiment(a, {ExperimentStatus::kCompleted, ExperimentStatus::kFailed}));
  EXPECT_FALSE(store->GetExperiment(a));
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM evaluations"), 2);
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM generations"), 1);
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM crosschecks"), 0);
  EXPECT_EQ(QueryInt(path, std::string("SELECT COUNT(*) FROM evaluations WHERE experiment_id = ").append(std::to_string(b))), 2);
  EXPECT_THROW(store->DeleteExperiment(a, {ExperimentStatus::kFailed}), Error);
}

// Every step-th evaluation in storing order, for plots of large experiments.
TEST(Store, EvaluationsEveryStep) {
  TempDir dir;
  auto store = Store::Open(dir.File("a.sqlite"));
  const auto a = store->CreateExperiment("a", "ga", "{}", 1, 10);
  const auto b = store->CreateExperiment("b", "ga", "{}", 1, 10);
  for (int i = 0; i < 10; ++i) {
    store->InsertEvaluation(Eval(a, i / 5, i % 5, 0.1 * i));
    store->InsertEvaluation(Eval(b, i / 5, i % 5, 0.2));
  }
  const auto every3 = store->EvaluationsEvery(a, 3);
  ASSERT_EQ(every3.size(), 4u);  // the 1st, 4th, 7th and 10th
  EXPECT_NEAR(every3[1].result.fitness, 0.3, 1e-12);
  EXPECT_NEAR(every3[3].result.fitness, 0.9, 1e-12);
  for (const auto& r : every3) EXPECT_EQ(r.experiment_id, a);
  EXPECT_EQ(store->EvaluationsEvery(a, 1).size(), 10u);
  EXPECT_THROW(store->EvaluationsEvery(a, 0), Error);
}

// A foreign key protects evaluations from pointing at a missing experiment.
TEST(Store, ForeignKeysAreEnforced) {
  TempDir dir;
  auto store = Store::Open(dir.File("a.sqlite"));
  EXPECT_THROW(store->InsertEvaluation(Eval(42, 0, 0, 0.1)), Error);
}

// Query filters, sorting and pagination.
TEST(Store, EvaluationQueries) {
  TempDir dir;
  auto store = Store::Open(dir.File("a.sqlite"));
  const auto id = store->CreateExperiment("e", "ga", "{}", 1, 10);
  for (int i = 0; i < 10; ++i) store->InsertEvaluation(Eval(id, i / 5, i % 5, i % 3 == 0 ? 0.0 : 0.1 * i));
  EvaluationQuery q;
  q.order_by = "fitness";
  q.descending = true;
  q.limit = 3;
  const auto top = store->Evaluations(id, q);
  ASSERT_EQ(top.size(), 3u);
  EXPECT_NEAR(top[0].result.fitness, 0.8, 1e-12);
  EXPECT_GE(top[1].result.fitness, top[2].result.fitness);
  q.offset = 3;
  EXPECT_LT(store->Evaluations(id, q)[0].result.fitness, top[2].result.fitness + 1e-12);
  EvaluationQuery fell;
  fell.fell = true;
  EXPECT_EQ(store->CountEvaluations(id, fell), 4);
  EvaluationQuery gen1;
  gen1.generation = 1;
  EXPECT_EQ(store->CountEvaluations(id, gen1), 5);
  EvaluationQuery bad;
  bad.order_by = "fitness; DROP TABLE evaluations";
  EXPECT_THROW(store->Evaluations(id, bad), Error);
}

// Generation rows are idempotent: inserting the same generation twice keeps the first.
TEST(Store, GenerationsAreIdempotent) {
  TempDir dir;
  auto store = Store::Open(dir.File("a.sqlite"));
  const auto id = store->CreateExperiment("e", "ga", "{}", 1, 10);
  GenerationRow g{id, 0, 0.9, 0.5, 0.1, 0.2, 5, ""};
  store->InsertGeneration(g);
  g.best_fitness = 0.1;
  store->InsertGeneration(g);
  const auto gens = store->Generations(id);
  ASSERT_EQ(gens.size(), 1u);
  EXPECT_EQ(gens[0].best_fitness, 0.9);
}

// Every indicator of the table has its own column, written and read back exactly: each gets a
// distinct value, checked through the row and through plain SQL by the indicator's name.
TEST(Store, EveryIndicatorHasAColumn) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  auto store = Store::Open(path);
  const auto id = store->CreateExperiment("e", "ga", "{}", 1, 1);
  EvaluationRow r = Eval(id, 0, 0, 0.0);
  double v = 1.0;
  for (const auto& spec : sim::kIndicators) {
    spec.set(r.result, spec.kind == sim::IndicatorKind::kFlag ? 1.0 : (v += 1.0) + (spec.kind == sim::IndicatorKind::kReal ? 0.25 : 0.0));
  }
  ASSERT_TRUE(store->InsertEvaluation(r));
  const auto back = store->GenerationEvaluations(id, 0).at(0);
  v = 1.0;
  for (const auto& spec : sim::kIndicators) {
    const double want = spec.kind == sim::IndicatorKind::kFlag ? 1.0 : (v += 1.0) + (spec.kind == sim::IndicatorKind::kReal ? 0.25 : 0.0);
    EXPECT_EQ(spec.get(back.result), want) << spec.name;
    if (spec.kind != sim::IndicatorKind::kReal) {
      EXPECT_EQ(QueryInt(path, "SELECT " + std::string(spec.name) + " FROM evaluations"), static_cast<std::int64_t>(want))
          << spec.name;
    }
  }
}

// A cancel racing a run's completion: whichever guarded transition lands first wins, and the
// other changes nothing, however the two connections interleave.
TEST(Store, CancelRacingCompletionNeverOverwritesIt) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  auto a = Store::Open(path);
  auto b = Store::Open(path);
  // Both outcomes, each forced: the winner commits first, then the loser's guarded statement
  // runs on the other connection and must change nothing (not the status, not the finish time).
  for (const bool cancel_first : {false, true}) {
    const auto id = a->CreateExperiment("ordered", "ga", "{}", 1, 1);
    ASSERT_TRUE(a->Transition(id, {ExperimentStatus::kQueued}, ExperimentStatus::kRunning));
    auto complete = [&] { return a->Transition(id, {ExperimentStatus::kRunning}, ExperimentStatus::kCompleted); };
    auto cancel = [&] {
      return b->Transition(id, {ExperimentStatus::kQueued, ExperimentStatus::kRunning}, ExperimentStatus::kCancelled);
    };
    ASSERT_TRUE(cancel_first ? cancel() : complete());
    const auto won = a->GetExperiment(id);
    EXPECT_FALSE(cancel_first ? complete() : cancel());
    const auto after = a->GetExperiment(id);
    EXPECT_EQ(after->status, cancel_first ? ExperimentStatus::kCancelled : ExperimentStatus::kCompleted);
    EXPECT_EQ(after->finished_at, won->finished_at);
  }
  // Then free-running races: exactly one of the two wins every time.
  int cancels_won = 0, completions_won = 0;
  for (int i = 0; i < 100; ++i) {
    const auto id = a->CreateExperiment("race", "ga", "{}", 1, 1);
    ASSERT_TRUE(a->Transition(id, {ExperimentStatus::kQueued}, ExperimentStatus::kRunning));
    bool completed = false, cancelled = false;
    std::thread runner([&] { completed = a->Transition(id, {ExperimentStatus::kRunning}, ExperimentStatus::kCompleted); });
    std::thread canceller([&] {
      cancelled = b->Transition(id, {ExperimentStatus::kQueued, ExperimentStatus::kRunning}, ExperimentStatus::kCancelled);
    });
    runner.join();
    canceller.join();
    ASSERT_NE(completed, cancelled) << "exactly one transition wins";
    const auto final_status = a->GetExperiment(id)->status;
    EXPECT_EQ(final_status, completed ? ExperimentStatus::kCompleted : ExperimentStatus::kCancelled);
    (completed ? completions_won : cancels_won)++;
  }
  EXPECT_EQ(cancels_won + completions_won, 100);
  RecordProperty("cancels_won", cancels_won);
  RecordProperty("completions_won", completions_won);
}

}  // namespace evogait::store

namespace evogait::store {

// A lease is taken by one owner at a time: renewed by its holder, refused to another while it
// runs, taken over once it expires, given up by its holder only, and gone with its experiment.
TEST(Store, LeasesHaveOneHolder) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  auto a = Store::Open(path);
  auto b = Store::Open(path);
  const auto id = a->CreateExperiment("leased", "ga", "{}", 1, 4);
  EXPECT_FALSE(a->GetLease(id));
  EXPECT_FALSE(a->AcquireLease(id + 100, "A", 30));  // no such experiment
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM experiment_leases"), 0);
  EXPECT_THROW(a->AcquireLease(id, "A", 0), Error);
  ASSERT_TRUE(a->AcquireLease(id, "A", 30));
  const auto first = a->GetLease(id);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->owner, "A");
  EXPECT_NEAR(first->expires_at_s - first->heartbeat_at_s, 30, 1e-3);
  EXPECT_FALSE(b->AcquireLease(id, "B", 30));  // held and alive
  EXPECT_FALSE(b->ReleaseLease(id, "B"));      // not B's to give up
  EXPECT_EQ(b->GetLease(id)->owner, "A");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(a->AcquireLease(id, "A", 30));  // renewed: same acquisition, later heartbeat
  const auto renewed = a->GetLease(id);
  EXPECT_EQ(renewed->acquired_at_s, first->acquired_at_s);
  EXPECT_GT(renewed->heartbeat_at_s, first->heartbeat_at_s);
  // A holder that stopped renewing: its lease is in the past, and B takes it.
  ASSERT_TRUE(a->AcquireLease(id, "A", 0.001));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(b->AcquireLease(id, "B", 30));
  EXPECT_EQ(a->GetLease(id)->owner, "B");
  EXPECT_GT(a->GetLease(id)->acquired_at_s, first->acquired_at_s);
  EXPECT_FALSE(a->AcquireLease(id, "A", 30));  // A, late, cannot take it back
  EXPECT_FALSE(a->AcquireLease(id, "A", 30, "C"));  // C is not the holder
  EXPECT_TRUE(a->AcquireLease(id, "A", 30, "B"));   // the caller knows B died
  EXPECT_EQ(a->GetLease(id)->owner, "A");
  EXPECT_TRUE(b->AcquireLease(id, "B", 30, "A"));
  EXPECT_TRUE(b->ReleaseLease(id, "B"));
  EXPECT_FALSE(a->GetLease(id));
  ASSERT_TRUE(a->AcquireLease(id, "A", 30));  // free again
  ASSERT_TRUE(a->Transition(id, {ExperimentStatus::kQueued}, ExperimentStatus::kCancelled));
  ASSERT_TRUE(a->DeleteExperiment(id, {ExperimentStatus::kCancelled}));
  EXPECT_EQ(QueryInt(path, "SELECT COUNT(*) FROM experiment_leases"), 0);
}

// Of many owners racing for one free lease at once, exactly one gets it.
TEST(Store, OneOfManyRacingOwnersGetsTheLease) {
  TempDir dir;
  const auto path = dir.File("a.sqlite");
  std::vector<std::unique_ptr<Store>> stores;
  for (int i = 0; i < 4; ++i) stores.push_back(Store::Open(path));
  for (int round = 0; round < 20; ++round) {
    const auto id = stores[0]->CreateExperiment("race", "ga", "{}", 1, 1);
    std::vector<int> won(stores.size(), 0);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < stores.size(); ++i)
      threads.emplace_back([&, i] { won[i] = stores[i]->AcquireLease(id, "owner" + std::to_string(i), 30); });
    for (auto& t : threads) t.join();
    int winners = 0;
    for (std::size_t i = 0; i < won.size(); ++i)
      if (won[i]) {
        ++winners;
        EXPECT_EQ(stores[0]->GetLease(id)->owner, "owner" + std::to_string(i));
      }
    EXPECT_EQ(winners, 1) << "round " << round;
  }
}

}  // namespace evogait::store
