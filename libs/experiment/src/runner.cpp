#include "evogait/experiment/runner.h"

#include <chrono>
#include <cstring>
#include <algorithm>
#include <map>
#include <optional>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/experiment/crosscheck.h"
#include "evogait/experiment/dispatch_order.h"
#include "evogait/sim/agreement.h"
#include "evogait/sim/trial_json.h"

namespace evogait::experiment {
namespace {

using GeneKey = std::array<double, gait::kGeneCount>;

struct StopRequested {};

bool SameBits(const GeneKey& a, const evolve::Point& b) {
  return b.size() == a.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

GeneKey KeyOf(const evolve::Point& p) {
  GeneKey k{};
  std::copy(p.begin(), p.end(), k.begin());
  return k;
}

}  // namespace

ExperimentConfig StoredConfig(const store::ExperimentRow& row) {
  return ExperimentConfigFromJson(ParseJson(row.config_json, "stored configuration"));
}

store::EvaluationRow MakeRow(std::int64_t experiment_id, const EvaluationJob& job, const EvaluationOutcome& out) {
  store::EvaluationRow r;
  r.experiment_id = experiment_id;
  r.generation = job.generation;
  r.individual = job.individual;
  r.genes = gait::ToVector(job.genome);
  r.result = out.result;
  r.wall_time_s = out.wall_time_s;
  r.worker = out.worker;
  if (!out.conditions.empty()) r.conditions_json = sim::ConditionsJson(out.conditions, out.condition_results).dump();
  return r;
}

namespace {

// The experiment's `crosscheck_top` best distinct genomes that have no crosscheck yet (so a
// resumed experiment does not repeat them), each run in Bullet and in MuJoCo with its stored
// trial options and seed, recorded; each pair's agreement is stored with its evaluation.
// Returns false on a stop request.
bool CrosscheckTop(store::Store& store, std::int64_t id, const ExperimentConfig& config, Evaluator& evaluator,
                   const RunHooks& hooks) {
  store::EvaluationQuery q;
  q.order_by = "fitness";
  q.descending = true;
  q.limit = 50 * config.crosscheck_top;
  std::vector<store::EvaluationRow> top;
  std::vector<GeneKey> seen;
  int already = 0;
  for (const auto& row : store.Evaluations(id, q)) {
    if (static_cast<int>(seen.size()) >= config.crosscheck_top) break;
    if (std::find(seen.begin(), seen.end(), row.genes) != seen.end()) continue;  // a cached copy
    seen.push_back(row.genes);
    if (!store.Crosschecks(row.id).empty()) {
      ++already;
      continue;
    }
    top.push_back(row);
  }
  if (top.empty()) return true;
  std::vector<EvaluationJob> jobs;
  for (std::size_t i = 0; i < top.size(); ++i) {
    for (EvaluationJob job :
         CrosscheckJobs(gait::FromVector(top[i].genes), TrialOptionsFor(config, top[i].generation, top[i].individual))) {
      job.experiment_id = id;
      job.generation = -1;  // not a generation of the search
      job.individual += static_cast<int>(2 * i);
      jobs.push_back(job);
    }
  }
  std::vector<std::optional<EvaluationOutcome>> outcomes(jobs.size());
  try {
    evaluator.Evaluate(jobs, [&](std::size_t j, const EvaluationOutcome& out) {
      outcomes[j] = out;
      if (hooks.should_stop && hooks.should_stop()) throw StopRequested{};
    });
  } catch (const StopRequested&) {
    return false;
  }
  for (std::size_t i = 0; i < top.size(); ++i) {
    store.InsertCrosscheck(CrosscheckRowOf(top[i].id, CrosscheckOf(*outcomes[2 * i], *outcomes[2 * i + 1])));
  }
  return true;
}

// The stored form of the current front: each member's evaluation (the first stored with its
// genome), its objectives in the indicators' own units, and the front's hypervolume.
store::ParetoRow FrontRow(std::int64_t id, int generation, const ExperimentConfig& config,
                          const std::vector<evolve::ParetoMember>& front,
                          const std::map<GeneKey, store::EvaluationRow>& known) {
  nlohmann::json members = nlohmann::json::array();
  std::vector<std::vector<double>> points;
  for (const auto& m : front) {
    const auto it = known.find(KeyOf(m.point));
    nlohmann::json objectives = nlohmann::json::object();
    for (std::size_t k = 0; k < config.nsga2.objectives.size(); ++k) {
      const auto& o = config.nsga2.objectives[k];
      objectives[o.indicator] = o.maximise ? -m.value.objectives[k] : m.value.objectives[k];
    }
    members.push_back({{"evaluation_id", it != known.end() ? nlohmann::json(it->second.id) : nlohmann::json(nullptr)},
                       {"objectives", objectives}});
    points.push_back(m.value.objectives);
  }
  return {id, generation, evolve::Hypervolume(points, ObjectiveReference(config)), members.dump()};
}

}  // namespace

RunOutcome RunExperiment(store::Store& store, std::int64_t id, Evaluator& evaluator, const RunHooks& hooks) {
  const auto row = store.GetExperiment(id);
  if (!row) throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(id) + " does not exist");
  ExperimentConfig config;
  try {
    config = StoredConfig(*row);
  } catch (const Error& e) {
    store.Transition(id, {store::ExperimentStatus::kQueued, store::ExperimentStatus::kRunning},
                     store::ExperimentStatus::kFailed, std::string("invalid stored configuration: ") + e.what());
    throw;
  }
  // Queued, interrupted while running, or failed and resumed; a cancelled or completed
  // experiment is not started again.
  if (!store.Transition(id, {store::ExperimentStatus::kQueued, store::ExperimentStatus::kRunning,
                             store::ExperimentStatus::kFailed},
                        store::ExperimentStatus::kRunning))
    return store.GetExperiment(id)->status == store::ExperimentStatus::kCompleted ? RunOutcome::kCompleted
                                                                                  : RunOutcome::kStopped;
  auto optimizer = MakeOptimizer(config);
  const evolve::SearchSpace space = MakeSearchSpace(config);
  std::map<GeneKey, store::EvaluationRow> known;  // every genome evaluated so far
  CostHistory costs;                              // what their trials cost (dispatch order)
  Progress progress;
  progress.generations = config.generations;
  progress.total = row->evaluations_total;
  progress.done = row->evaluations_done;
  progress.best_fitness = row->best_fitness.value_or(0.0);
  const auto start = std::chrono::steady_clock::now();
  long long done_here = 0;
  auto report = [&] {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.evaluations_per_s = wall > 0 ? static_cast<double>(done_here) / wall : 0.0;
    progress.eta_s = progress.evaluations_per_s > 0
                         ? static_cast<double>(progress.total - progress.done) / progress.evaluations_per_s
                         : 0.0;
    if (hooks.on_progress) hooks.on_progress(progress);
  };

  for (int g = 0; g < config.generations && !optimizer->Exhausted(); ++g) {
    if (hooks.should_stop && hooks.should_stop()) return RunOutcome::kStopped;
    progress.generation = g;
    const std::vector<evolve::Point> points = optimizer->Ask();
    std::vector<std::optional<store::EvaluationRow>> rows(points.size());
    for (auto& stored : store.GenerationEvaluations(id, g)) {
      const auto k = static_cast<std::size_t>(stored.individual);
      if (k >= points.size() || !SameBits(stored.genes, points[k])) {
        const std::string msg = "stored evaluation (generation " + std::to_string(g) + ", individual " +
                                std::to_string(stored.individual) +
                                ") differs from the replayed optimiser: the configuration or the program changed";
        store.Transition(id, {store::ExperimentStatus::kRunning}, store::ExperimentStatus::kFailed, msg);
        throw Error(ErrorCode::kFailedPrecondition, msg);
      }
      rows[k] = stored;
    }
    std::vector<EvaluationJob> jobs;
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (rows[k]) continue;
      EvaluationJob job;
      job.experiment_id = id;
      job.generation = g;
      job.individual = static_cast<int>(k);
      GeneKey v = KeyOf(points[k]);
      job.genome = gait::FromVector(v);
      job.options = TrialOptionsFor(config, g, static_cast<int>(k));
      job.robust = config.robust;
      // Identical genome and options give identical results: reuse what is stored. Only when
      // the trial seed does not matter: with start noise or robust conditions each individual's
      // seed draws new perturbations, and a re-asked elite must face them afresh.
      const bool seed_free = config.trial.start_noise_deg == 0.0 && config.robust.conditions == 0;
      auto hit = known.find(v);
      if (hit != known.end() && seed_free) {
        store::EvaluationRow copy = hit->second;
        copy.generation = g;
        copy.individual = job.individual;
        copy.wall_time_s = 0.0;
        copy.worker = kCachedWorker;
        store.InsertEvaluation(copy);
        rows[k] = copy;
        ++progress.done;
        continue;
      }
      jobs.push_back(job);
    }
    {
      // Longest predicted trial first: the generation's tail is then short trials.
      std::vector<std::vector<double>> pending;
      for (const auto& job : jobs)
        pending.push_back(space.ToUnit(points[static_cast<std::size_t>(job.individual)]));
      std::vector<EvaluationJob> ordered;
      for (std::size_t j : LongestPredictedFirst(space, pending, costs))
        ordered.push_back(std::move(jobs[j]));
      jobs = std::move(ordered);
    }
    try {
      evaluator.Evaluate(jobs, [&](std::size_t j, const EvaluationOutcome& out) {
        store::EvaluationRow r = MakeRow(id, jobs[j], out);
        if (store.InsertEvaluation(r)) ++progress.done;
        rows[static_cast<std::size_t>(jobs[j].individual)] = r;
        progress.best_fitness = std::max(progress.best_fitness, r.result.fitness);
        ++done_here;
        report();
        if (hooks.should_stop && hooks.should_stop()) throw StopRequested{};
      });
    } catch (const StopRequested&) {
      return RunOutcome::kStopped;
    }
    // The ids the store gave this generation's rows (the Pareto front names its members by them).
    for (const auto& stored : store.GenerationEvaluations(id, g)) {
      const auto k = static_cast<std::size_t>(stored.individual);
      if (k < rows.size() && rows[k]) rows[k]->id = stored.id;
    }
    std::vector<double> fitness;
    for (std::size_t k = 0; k < points.size(); ++k) {
      fitness.push_back(rows[k]->result.fitness);
      known.emplace(KeyOf(points[k]), *rows[k]);
      if (rows[k]->worker != kCachedWorker)
        costs.Add({space.ToUnit(points[k]), static_cast<double>(rows[k]->result.physics_steps)});
      progress.best_fitness = std::max(progress.best_fitness, rows[k]->result.fitness);
    }
    if (optimizer->objective_count() > 0) {
      std::vector<evolve::ObjectiveValue> values;
      for (std::size_t k = 0; k < points.size(); ++k) values.push_back(ObjectiveValueOf(config, rows[k]->result));
      optimizer->TellObjectives(points, values);
      store.InsertParetoFront(FrontRow(id, g, config, optimizer->ParetoFront(), known));
    } else {
      optimizer->Tell(points, fitness);
    }
    const auto stats = evolve::Summarise(space, g, points, fitness);
    store.InsertGeneration({id, g, stats.best, stats.mean, stats.worst, stats.diversity,
                            static_cast<int>(points.size()), ""});
    report();
  }
  if (config.crosscheck_top > 0 && !CrosscheckTop(store, id, config, evaluator, hooks)) return RunOutcome::kStopped;
  // A cancel that landed while the last trials finished wins: completed never overwrites it.
  if (!store.Transition(id, {store::ExperimentStatus::kRunning}, store::ExperimentStatus::kCompleted))
    return RunOutcome::kStopped;
  return RunOutcome::kCompleted;
}

nlohmann::json EvaluationToJson(const store::EvaluationRow& r) {
  return {{"id", r.id},
          {"generation", r.generation},
          {"individual", r.individual},
          {"genome", gait::ToJson(gait::FromVector(r.genes))},
          {"indicators", sim::ToJson(r.result)},
          {"fitness", r.result.fitness},
          {"wall_time_s", r.wall_time_s},
          {"worker", r.worker},
          {"conditions", r.conditions_json.empty() ? nlohmann::json(nullptr) : ParseJson(r.conditions_json, "conditions")},
          {"created_at", r.created_at}};
}

nlohmann::json Summary(const store::Store& store, std::int64_t id) {
  const auto row = store.GetExperiment(id);
  if (!row) throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(id) + " does not exist");
  nlohmann::json j = {{"experiment_id", id},
                      {"name", row->name},
                      {"status", store::ToString(row->status)},
                      {"evaluations", row->evaluations_done},
                      {"evaluations_total", row->evaluations_total}};
  if (!row->error.empty()) j["error"] = row->error;
  const auto best = store.Best(id);
  j["best"] = best ? EvaluationToJson(*best) : nlohmann::json(nullptr);
  return j;
}

}  // namespace evogait::experiment
