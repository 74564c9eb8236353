#include "evogait/experiment/runner.h"
#include "evogait/experiment/dispatch_order.h"
#include "evogait/local_evaluator/local_evaluator.h"
#include "evogait/engines/trial.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <map>

#include "evogait/common/error.h"
#include "sim_test_util.h"
#include "temp_dir.h"

namespace evogait::experiment {
namespace {

ExperimentConfig Small(const std::string& algorithm) {
  ExperimentConfig c;
  c.name = "small";
  c.algorithm = algorithm;
  c.population_size = 6;
  c.generations = 3;
  c.seed = 5;
  c.ga.elitism = 2;
  c.initial = "stance";
  c.trial.duration_s = 1.0;
  c.trial.settle_s = 0.2;
  return c;
}

std::int64_t Submit(store::Store& s, const ExperimentConfig& c) {
  return s.CreateExperiment(c.name, c.algorithm, ToJson(c).dump(), static_cast<std::int64_t>(c.seed),
                            PlannedEvaluations(c));
}

std::vector<store::EvaluationRow> All(const store::Store& s, std::int64_t id) {
  store::EvaluationQuery q;
  q.order_by = "id";
  q.limit = 100000;
  auto rows = s.Evaluations(id, q);
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::tie(a.generation, a.individual) < std::tie(b.generation, b.individual);
  });
  return rows;
}

bool SameRun(const std::vector<store::EvaluationRow>& a, const std::vector<store::EvaluationRow>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].generation != b[i].generation || a[i].individual != b[i].individual) return false;
    if (std::memcmp(a[i].genes.data(), b[i].genes.data(), sizeof(double) * a[i].genes.size()) != 0) return false;
    if (std::memcmp(&a[i].result.fitness, &b[i].result.fitness, sizeof(double)) != 0) return false;
    if (std::memcmp(&a[i].result.indicators.distance_m, &b[i].result.indicators.distance_m, sizeof(double)) != 0) return false;
  }
  return true;
}

// Runs the experiment once per entry, each run stopped after that many stored evaluations.
void RunStoppingAfter(store::Store& s, std::int64_t id, Evaluator& ev, std::initializer_list<int> stops) {
  for (int stop_after : stops) {
    int seen = 0;
    RunHooks hooks;
    hooks.on_progress = [&](const Progress&) { ++seen; };
    hooks.should_stop = [&] { return seen >= stop_after; };
    RunExperiment(s, id, ev, hooks);
  }
}

}  // namespace

// A whole experiment: one row per evaluation, one per generation, status completed.
TEST(Runner, CompletesWithOneRowPerEvaluation) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  const auto c = Small("ga");
  const auto id = Submit(*s, c);
  LocalEvaluator ev(Nao(), 2, "test");
  int progress_calls = 0;
  RunHooks hooks;
  hooks.on_progress = [&](const Progress& p) {
    ++progress_calls;
    EXPECT_LE(p.done, p.total);
  };
  EXPECT_EQ(RunExperiment(*s, id, ev, hooks), RunOutcome::kCompleted);
  const auto row = s->GetExperiment(id);
  EXPECT_EQ(row->status, store::ExperimentStatus::kCompleted);
  EXPECT_EQ(row->evaluations_done, 18);
  EXPECT_EQ(All(*s, id).size(), 18u);
  EXPECT_EQ(s->Generations(id).size(), 3u);
  EXPECT_GT(progress_calls, 0);
  for (const auto& g : s->Generations(id)) {
    EXPECT_GE(g.best_fitness, g.mean_fitness);
    EXPECT_GE(g.mean_fitness, g.worst_fitness);
    EXPECT_EQ(g.evaluations, 6);
  }
}

// The same seed gives the same run, bit for bit; another seed gives another run.
TEST(Runner, SameSeedSameRun) {
  for (const char* algorithm : {"ga", "cmaes", "random"}) {
    TempDir dir;
    auto a = store::Store::Open(dir.File("a.sqlite"));
    auto b = store::Store::Open(dir.File("b.sqlite"));
    auto c = Small(algorithm);
    const auto ia = Submit(*a, c);
    const auto ib = Submit(*b, c);
    LocalEvaluator one(Nao(), 1, "one"), two(Nao(), 2, "two");
    RunExperiment(*a, ia, one);
    RunExperiment(*b, ib, two);
    EXPECT_TRUE(SameRun(All(*a, ia), All(*b, ib))) << algorithm;
    c.seed = 6;
    const auto ic = Submit(*b, c);
    RunExperiment(*b, ic, two);
    EXPECT_FALSE(SameRun(All(*a, ia), All(*b, ic))) << algorithm;
  }
}

// Stopped after a few evaluations and resumed, the run equals one never interrupted, and no
// evaluation is stored twice.
TEST(Runner, StopAndResumeEqualsUninterrupted) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  const auto c = Small("ga");
  const auto reference = Submit(*s, c);
  const auto resumed = Submit(*s, c);
  LocalEvaluator ev(Nao(), 2, "test");
  RunExperiment(*s, reference, ev);
  RunStoppingAfter(*s, resumed, ev, {4, 9, 13});
  EXPECT_EQ(RunExperiment(*s, resumed, ev), RunOutcome::kCompleted);
  EXPECT_TRUE(SameRun(All(*s, reference), All(*s, resumed)));
  EXPECT_EQ(s->Best(reference)->result.fitness, s->Best(resumed)->result.fitness);
  EXPECT_EQ(s->Generations(resumed).size(), 3u);
}

// A generation's trials are dispatched longest predicted first: generation 0 (nothing to
// predict from) in index order, later ones in the order predicted from the stored rows of the
// earlier generations. Every trial is dispatched once.
TEST(Runner, DispatchesLongestPredictedTrialsFirst) {
  class Recording : public Evaluator {
   public:
    explicit Recording(Evaluator& inner) : inner_(inner) {}
    void Evaluate(
        const std::vector<EvaluationJob>& jobs,
        const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done) override {
      std::vector<int> order;
      for (const auto& j : jobs) order.push_back(j.individual);
      if (!jobs.empty()) dispatched[jobs.front().generation] = order;
      inner_.Evaluate(jobs, on_done);
    }
    std::map<int, std::vector<int>> dispatched;

   private:
    Evaluator& inner_;
  };
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  auto c = Small("ga");
  c.population_size = 10;
  c.generations = 4;
  c.initial = "uniform";  // random genomes fall at different times, so costs differ
  const auto id = Submit(*s, c);
  LocalEvaluator local(Nao(), 1, "test");
  Recording ev(local);
  RunExperiment(*s, id, ev);
  const auto rows = All(*s, id);
  // The prediction itself is tested in dispatch_order_test.cpp; here, that the runner predicts
  // from the right history (every genome simulated in earlier generations, no cached copies)
  // and dispatches in that order.
  const auto space = MakeSearchSpace(c);
  bool reordered = false;
  for (const auto& [g, order] : ev.dispatched) {
    CostHistory earlier;
    for (const auto& r : rows)
      if (r.generation < g && r.worker != kCachedWorker)
        earlier.Add({space.ToUnit({r.genes.begin(), r.genes.end()}),
                     static_cast<double>(r.result.physics_steps)});
    std::vector<int> simulated;
    std::vector<std::vector<double>> pending;
    for (const auto& r : rows)
      if (r.generation == g && r.worker != kCachedWorker) {
        simulated.push_back(r.individual);
        pending.push_back(space.ToUnit({r.genes.begin(), r.genes.end()}));
      }
    std::vector<int> expected;
    for (std::size_t k : LongestPredictedFirst(space, pending, earlier))
      expected.push_back(simulated[k]);
    EXPECT_EQ(order, expected) << "generation " << g;
    if (g == 0) {
      EXPECT_EQ(order, simulated);
    }
    reordered = reordered || order != simulated;
  }
  EXPECT_EQ(ev.dispatched.size(), 4u);
  EXPECT_TRUE(reordered);  // falls make the costs differ, so some generation leaves index order
}

// NSGA-II: every generation stores its Pareto front, whose members are stored evaluations none
// of which dominates another, with its hypervolume; stopped and resumed, the run and its fronts
// equal one never interrupted.
TEST(Runner, Nsga2StoresParetoFrontsAndResumesToTheSameRun) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  auto c = Small("nsga2");
  c.nsga2.objectives = {{"speed_mps", true, 0.0}, {"foot_slip_mps", false, 0.5}};
  const auto reference = Submit(*s, c);
  const auto resumed = Submit(*s, c);
  LocalEvaluator ev(Nao(), 2, "test");
  EXPECT_EQ(RunExperiment(*s, reference, ev), RunOutcome::kCompleted);
  const auto fronts = s->ParetoFronts(reference);
  ASSERT_EQ(fronts.size(), 3u);
  std::map<std::int64_t, store::EvaluationRow> by_id;
  for (const auto& r : All(*s, reference)) by_id[r.id] = r;
  for (const auto& f : fronts) {
    const auto members = nlohmann::json::parse(f.members_json);
    ASSERT_FALSE(members.empty());
    EXPECT_GE(f.hypervolume, 0.0);
    std::vector<std::pair<double, double>> values;
    for (const auto& m : members) {
      const auto& row = by_id.at(m["evaluation_id"].get<std::int64_t>());
      EXPECT_FALSE(row.result.indicators.fell);
      EXPECT_EQ(m["objectives"]["speed_mps"].get<double>(), row.result.indicators.speed_mps);
      EXPECT_EQ(m["objectives"]["foot_slip_mps"].get<double>(), row.result.indicators.foot_slip_mps);
      values.emplace_back(row.result.indicators.speed_mps, row.result.indicators.foot_slip_mps);
    }
    for (const auto& a : values)
      for (const auto& b : values)
        EXPECT_FALSE(a.first >= b.first && a.second <= b.second && (a.first > b.first || a.second < b.second))
            << "a front member dominates another";
  }
  EXPECT_GE(fronts[2].hypervolume, fronts[0].hypervolume);  // elitist: the front never loses ground
  RunStoppingAfter(*s, resumed, ev, {5, 11});
  EXPECT_EQ(RunExperiment(*s, resumed, ev), RunOutcome::kCompleted);
  EXPECT_TRUE(SameRun(All(*s, reference), All(*s, resumed)));
  const auto again = s->ParetoFronts(resumed);
  ASSERT_EQ(again.size(), 3u);
  for (std::size_t g = 0; g < 3; ++g) EXPECT_EQ(again[g].hypervolume, fronts[g].hypervolume);
}

// Elites asked again are not simulated again: their rows are copies marked "cache".
TEST(Runner, RepeatedGenomesComeFromTheCache) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  const auto id = Submit(*s, Small("ga"));
  LocalEvaluator ev(Nao(), 2, "test");
  RunExperiment(*s, id, ev);
  const auto rows = All(*s, id);
  int cached = 0;
  for (const auto& r : rows) {
    if (r.worker != kCachedWorker) continue;
    ++cached;
    const auto original = std::find_if(rows.begin(), rows.end(), [&](const auto& o) {
      return o.worker != kCachedWorker &&
             std::memcmp(o.genes.data(), r.genes.data(), sizeof(double) * 10) == 0;
    });
    ASSERT_NE(original, rows.end());
    EXPECT_EQ(original->result.fitness, r.result.fitness);
  }
  EXPECT_GE(cached, 2);  // the two elites of generations 1 and 2
}

// Under robust scoring elites are tried again under fresh conditions: nothing comes from the cache.
TEST(Runner, RobustScoringRetestsElites) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  auto c = Small("ga");
  c.population_size = 4;
  c.generations = 2;
  c.robust.conditions = 2;
  const auto id = Submit(*s, c);
  LocalEvaluator ev(Nao(), 2, "test");
  RunExperiment(*s, id, ev);
  const auto rows = All(*s, id);
  ASSERT_EQ(rows.size(), 8u);
  for (const auto& r : rows) {
    EXPECT_NE(r.worker, kCachedWorker);
    EXPECT_FALSE(r.conditions_json.empty());
  }
}

// An experiment stored before the servo's response time became 2 ms by default carries no
// response time in its configuration. Resumed after the upgrade, it goes on with the one-step
// law it began with (migration 0010): the same run as one made with that law throughout, its
// robust conditions at 1 ms included, where the two laws differ.
TEST(Runner, AnExperimentStoredBeforeTheResponseTimeDefaultResumesOnItsLaw) {
  TempDir dir;
  auto c = Small("ga");
  c.population_size = 4;
  c.generations = 2;
  c.robust.conditions = 2;
  c.robust.ranges.time_steps_s = {0.001};
  c.trial.servo.velocity_response_s = 0.0;
  LocalEvaluator ev(Nao(), 2, "test");

  auto reference = store::Store::Open(dir.File("reference.sqlite"));
  const auto ref_id = Submit(*reference, c);
  RunExperiment(*reference, ref_id, ev);

  const auto path = dir.File("old.sqlite");
  std::int64_t id = 0;
  {
    auto s = store::Store::Open(path);
    id = Submit(*s, c);
    RunStoppingAfter(*s, id, ev, {4});  // the first generation, as the program before ran it
    ASSERT_EQ(All(*s, id).size(), 4u);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "UPDATE experiments SET config = json_remove(config, "
                         "'$.trial.servo.velocity_response_s'); "
                         "DROP TABLE experiment_leases; ALTER TABLE evaluations DROP COLUMN swing_clearance_m; "
                         "ALTER TABLE evaluations DROP COLUMN ankle_pitch_gyro_gain_s; "
                         "ALTER TABLE evaluations DROP COLUMN ankle_roll_gyro_gain_s; "
                         "ALTER TABLE evaluations DROP COLUMN hip_roll_gyro_gain_s; "
                         "ALTER TABLE evaluations DROP COLUMN heading_gain_per_rad; "
                         "ALTER TABLE evaluations DROP COLUMN cop_margin_min_m; "
                         "ALTER TABLE evaluations DROP COLUMN cop_within_share; "
                         "PRAGMA user_version = 9;",  // as schema 9 was
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);

  auto s = store::Store::Open(path);
  EXPECT_EQ(StoredConfig(*s->GetExperiment(id)).trial.servo.velocity_response_s, 0.0);
  RunExperiment(*s, id, ev);
  EXPECT_TRUE(SameRun(All(*s, id), All(*reference, ref_id)));

  // The same run on the default response time is another run: the test tells them apart.
  auto c2 = c;
  c2.trial.servo.velocity_response_s = 0.002;
  const auto other = Submit(*reference, c2);
  RunExperiment(*reference, other, ev);
  EXPECT_FALSE(SameRun(All(*reference, other), All(*reference, ref_id)));
}

// A stored row that contradicts the replay fails the experiment instead of mixing two runs.
TEST(Runner, ContradictingStoredRowsFailTheExperiment) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  const auto id = Submit(*s, Small("random"));
  store::EvaluationRow forged;
  forged.experiment_id = id;
  forged.generation = 0;
  forged.individual = 2;
  forged.worker = "forged";
  s->InsertEvaluation(forged);
  LocalEvaluator ev(Nao(), 2, "test");
  try {
    RunExperiment(*s, id, ev);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFailedPrecondition);
  }
  EXPECT_EQ(s->GetExperiment(id)->status, store::ExperimentStatus::kFailed);
}

// A missing experiment is a not-found error.
TEST(Runner, MissingExperiment) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  LocalEvaluator ev(Nao(), 1, "test");
  try {
    RunExperiment(*s, 42, ev);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotFound);
  }
}

// The summary names the best evaluation with its genome and indicators.
TEST(Runner, SummaryHasTheBest) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("e.sqlite"));
  const auto id = Submit(*s, Small("random"));
  LocalEvaluator ev(Nao(), 2, "test");
  RunExperiment(*s, id, ev);
  const auto j = Summary(*s, id);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["evaluations"], 18);
  EXPECT_EQ(j["best"]["fitness"].get<double>(), s->Best(id)->result.fitness);
  EXPECT_TRUE(j["best"]["genome"].contains("swing_amplitude"));
}

// With crosscheck_top, the best distinct genomes are judged in both engines when the experiment
// completes: Bullet's half equals the stored evaluation bit for bit (same options and seed),
// MuJoCo's is a real MuJoCo trial, and running the experiment again adds none twice.
TEST(Runner, CrosscheckTopJudgesTheBestInBothEngines) {
  TempDir dir;
  auto s = store::Store::Open(dir.File("x.sqlite"));
  auto c = Small("ga");
  c.crosscheck_top = 2;
  const auto id = Submit(*s, c);
  LocalEvaluator ev(Nao(), 2, "test");
  ASSERT_EQ(RunExperiment(*s, id, ev), RunOutcome::kCompleted);
  store::EvaluationQuery q;
  q.order_by = "fitness";
  q.descending = true;
  q.limit = 100;
  int checked = 0;
  for (const auto& row : s->Evaluations(id, q)) {
    const auto checks = s->Crosschecks(row.id);
    if (checks.empty()) continue;
    ++checked;
    ASSERT_EQ(checks.size(), 1u);
    const auto bullet = nlohmann::json::parse(checks[0].bullet_json);
    EXPECT_EQ(bullet["distance_m"].get<double>(), row.result.indicators.distance_m);
    EXPECT_EQ(bullet["fitness"].get<double>(), row.result.fitness);
    sim::TrialOptions o = c.trial;
    o.seed = TrialSeed(c.seed, row.generation, row.individual);
    o.engine = sim::EngineKind::kMujoco;
    const auto mujoco = sim::EvaluateGait(*Nao(), gait::FromVector(row.genes), o);
    EXPECT_EQ(nlohmann::json::parse(checks[0].mujoco_json)["distance_m"].get<double>(), mujoco.indicators.distance_m);
    EXPECT_TRUE(nlohmann::json::parse(checks[0].agreement_json).contains("torso_path_rms_m"));
  }
  EXPECT_EQ(checked, 2);
  EXPECT_EQ(s->GetExperiment(id)->status, store::ExperimentStatus::kCompleted);
  EXPECT_EQ(RunExperiment(*s, id, ev), RunOutcome::kCompleted);  // nothing more to do
  int after = 0;
  for (const auto& row : s->Evaluations(id, q)) after += static_cast<int>(s->Crosschecks(row.id).size());
  EXPECT_EQ(after, 2);
}

}  // namespace evogait::experiment
