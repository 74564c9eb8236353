// An experiment: which optimiser searches the gait genome, with what budget and seed, and how
// each genome is tried. One JSON document, validated with messages that name the field:
//
//   {"name": "demo", "algorithm": "ga", "population_size": 20, "generations": 10, "seed": 7,
//    "ga": {"tournament_size": 3, "crossover_rate": 0.9, "mutation_rate": 0.1, "elitism": 2},
//    "fitness": {"preset": "paper"}, "trial": {"duration_s": 10}}
//
// Optional: "cmaes": {"initial_sigma"}, "fixed_genes": {"frequency_hz": 1.0} (the paper fixes
// the frequency), "snap_to_levels": true (the paper's discretised genome), "initial":
// "uniform" | "stance" (the first population drawn around the neutral standing stance),
// "initial_genomes": [genome, ...] (e.g. the best of an earlier experiment), "initial_spread",
// "robust": {"conditions": 4, "aggregate": "worst"} (each genome tried under perturbed
// conditions, docs/concepts/robust-scoring.md).
#pragma once

#include <cstdint>
#include <array>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evogait/common/fields.h"
#include "evogait/evolve/optimizer.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/options.h"
#include "evogait/sim/trial_result.h"
#include "evogait/sim/conditions.h"

namespace evogait::experiment {

// Limits that protect the machine from a runaway submission.
inline constexpr int kMaxPopulation = 1000;
inline constexpr int kMaxGenerations = 10000;
inline constexpr long long kMaxEvaluations = 200000;
inline constexpr double kMaxTrialDurationS = 60.0;

// One objective of a multi-objective ("nsga2") experiment: an indicator (sim::kIndicators) to
// maximise or minimise, and the reference value that bounds the hypervolume (a gait counts
// towards it only when better than the reference in every objective).
struct Objective {
  std::string indicator;
  bool maximise = true;
  double reference = 0.0;
};

// "nsga2": {"objectives": [{"indicator", "goal": "max"|"min", "reference"}], "crossover_rate",
// "crossover", "mutation_rate", "mutation_sigma"}. The default objectives: speed (max, 0 m/s),
// foot slip (min, 0.5 m/s) and lateral deviation (min, 1 m).
struct Nsga2Config {
  std::vector<Objective> objectives = {
      {"speed_mps", true, 0.0}, {"foot_slip_mps", false, 0.5}, {"lateral_deviation_m", false, 1.0}};
  evolve::Nsga2Options options;
};

struct ExperimentConfig {
  // The defaults are the choices that learn a walking gait in a small budget (docs/concepts/optimisers.md,
  // "Defaults"): the first population around the standing stance, the upright fitness (a fall
  // later scores more, so early generations have a gradient), a mutation rate of 0.2 and the
  // frequency fixed at 2 Hz as the paper fixes it (give "fixed_genes": {} to search it too).
  std::string name = "experiment";
  std::string algorithm = "ga";  // ga, cmaes, random, grid, nsga2
  // The gait model searched: the paper's open-loop CPG (its feedback gains held at 0), or the
  // CPG with feedback, whose gains are searched too (gait/controller.h).
  gait::GaitModel gait_model = gait::GaitModel::kCpg;
  int population_size = 20;
  int generations = 10;
  std::uint64_t seed = 0;
  evolve::GaOptions ga = [] {
    evolve::GaOptions g;
    g.mutation_rate = 0.2;
    return g;
  }();
  evolve::CmaesOptions cmaes;
  Nsga2Config nsga2;
  bool snap_to_levels = false;
  std::map<std::string, double> fixed_genes = {{"frequency_hz", 2.0}};
  // The range the frequency gene is searched in (Table I leaves it open). The default, 0.5-2 Hz,
  // ends at the gait cycle of the fastest real Nao walks (B-Human, rUNSWift: 0.25 s steps), see
  // docs/concepts/gait-model.md. It must lie inside gait::GeneSpecs()' 0.1-2.5 Hz; grid levels every 0.1 Hz.
  std::array<double, 2> frequency_range_hz = {0.5, 2.0};
  std::string initial = "stance";  // uniform, stance
  std::vector<gait::Genome> initial_genomes;
  double initial_spread = 0.1;
  sim::TrialOptions trial = [] {  // trial.fitness holds the "fitness" section
    sim::TrialOptions t;
    t.fitness.preset = sim::FitnessPreset::kUpright;
    return t;
  }();
  sim::RobustOptions robust;  // "robust": {"conditions", "aggregate", "k", "ranges"}
  // When the experiment completes, its crosscheck_top best genomes are judged in Bullet and in
  // MuJoCo (docs/concepts/engines.md) and the results stored with their evaluations.
  int crosscheck_top = 0;

  // Upper bound of evaluations: population x generations (the grid may have fewer points).
  long long EvaluationsTotal() const;
};

// The fields with a JSON form of their own (fields.h's codecs).
struct FixedGenesCodec {
  static void Read(const nlohmann::json& j, const std::string& path, std::map<std::string, double>& x);
  static nlohmann::json Write(const std::map<std::string, double>& x);
  static nlohmann::json Schema(const std::map<std::string, double>& x);
};
struct FrequencyRangeCodec {
  static void Read(const nlohmann::json& j, const std::string& path, std::array<double, 2>& x);
  static nlohmann::json Write(const std::array<double, 2>& x);
  static nlohmann::json Schema(const std::array<double, 2>& x);
};
struct GenomesCodec {
  static void Read(const nlohmann::json& j, const std::string& path, std::vector<gait::Genome>& x);
  static nlohmann::json Write(const std::vector<gait::Genome>& x);
  static nlohmann::json Schema(const std::vector<gait::Genome>& x);
};
struct ObjectivesCodec {
  static void Read(const nlohmann::json& j, const std::string& path, std::vector<Objective>& x);
  static nlohmann::json Write(const std::vector<Objective>& x);
  static nlohmann::json Schema(const std::vector<Objective>& x);
};

inline constexpr fields::Choices<std::string_view, 5> kAlgorithms{
    {{"ga", "ga"}, {"cmaes", "cmaes"}, {"random", "random"}, {"grid", "grid"}, {"nsga2", "nsga2"}}};
inline constexpr fields::Choices<std::string_view, 2> kInitials{{{"uniform", "uniform"}, {"stance", "stance"}}};

// The fields, each declared once (fields.h). The "fitness" section is the trial's: it is read
// from either place and written at the top level.
template <class V>
void Fields(V& v, Nsga2Config& c) {
  v.Value("objectives", c.objectives, ObjectivesCodec{},
          "1 to 6 objectives: an indicator, \"max\" or \"min\", and the reference that bounds the hypervolume.");
  Fields(v, c.options);
}

template <class V>
void Fields(V& v, ExperimentConfig& c) {
  using fields::Between;
  v.Text("name", c.name, Between(1, 200), "The experiment's name.");
  v.Enum("algorithm", c.algorithm, kAlgorithms, "The optimiser: ga, cmaes, random search, grid search or nsga2.");
  v.Enum("gait_model", c.gait_model, gait::kGaitModels,
         "cpg: the paper's open-loop CPG (Table I's genes); cpg-feedback: the CPG with gyro and heading feedback, its "
         "four gains searched too.");
  v.Integer("population_size", c.population_size, Between(1, kMaxPopulation), "Genomes per generation.");
  v.Integer("generations", c.generations, Between(1, kMaxGenerations), "Generations to run.");
  v.Unsigned("seed", c.seed, "The experiment's seed: the same seed gives the same run.");
  v.Object("ga", c.ga, "The genetic algorithm.");
  v.Object("cmaes", c.cmaes, "CMA-ES.");
  v.Object("nsga2", c.nsga2, "NSGA-II, multi-objective.");
  v.Object("trial", c.trial, "How each genome is tried.");
  v.Object("fitness", c.trial.fitness, "How the indicators become one fitness (also accepted as trial.fitness).");
  v.Value("fixed_genes", c.fixed_genes, FixedGenesCodec{}, "Genes held at a value, by gene name; given, it replaces the default set.");
  v.Value("frequency_range_hz", c.frequency_range_hz, FrequencyRangeCodec{}, "[min, max] of the frequency gene.");
  v.Object("robust", c.robust, "Each genome tried under perturbed conditions.");
  v.Integer("crosscheck_top", c.crosscheck_top, Between(0, 20),
            "When the experiment completes, this many of its best distinct genomes are judged in Bullet and in MuJoCo.");
  v.Bool("snap_to_levels", c.snap_to_levels, "Genes snapped to the paper's discretised levels.");
  v.Enum("initial", c.initial, kInitials, "The first population: uniform over the ranges, or around the standing stance.");
  v.Number("initial_spread", c.initial_spread, fields::AboveUpTo(0, 1), "Spread of the first population around its points, in unit space.");
  v.Value("initial_genomes", c.initial_genomes, GenomesCodec{}, "Genomes placed in the first population (at most population_size).");
}

// Parses and validates; throws Error(kInvalidArgument) naming the field.
ExperimentConfig ExperimentConfigFromJson(const nlohmann::json& j);
void Validate(const ExperimentConfig& c);
// Notes on a submitted configuration (the JSON as given, and its parsed form), one sentence each:
// a trial.physics (or trial.engine) setting that every robust condition replaces decides only the
// nominal trial (crosschecks, replays). Empty when there is nothing to say.
std::vector<std::string> SubmissionNotes(const nlohmann::json& submitted,
                                         const ExperimentConfig& c);
nlohmann::json ToJson(const ExperimentConfig& c);

// The genome as a search space, with the configured genes fixed (and the feedback gains at 0
// for the open-loop model).
evolve::SearchSpace MakeSearchSpace(const ExperimentConfig& c);
std::unique_ptr<evolve::Optimizer> MakeOptimizer(const ExperimentConfig& c);

// The objective value of one result for a multi-objective optimiser: every objective minimised
// (a maximised indicator negated), and a fall as a constraint violation, the gait time it did
// not walk (at least 1e-6 s), so that any gait that stays up beats any that falls.
evolve::ObjectiveValue ObjectiveValueOf(const ExperimentConfig& c, const sim::TrialResult& r);
// The reference point in the same minimised form.
std::vector<double> ObjectiveReference(const ExperimentConfig& c);

// Evaluations the experiment will run: population x generations, or fewer for a grid smaller
// than that.
long long PlannedEvaluations(const ExperimentConfig& c);

// The neutral standing stance as a genome: amplitudes 0, offsets of the neutral posture.
gait::Genome StanceGenome();

// Seed of the trial of one individual: a SplitMix64 hash of the experiment seed, generation
// and index, so trials are reproducible and independent of evaluation order.
std::uint64_t TrialSeed(std::uint64_t experiment_seed, int generation, int individual);
// The trial options of one individual: the experiment's, with that individual's TrialSeed. The
// one place that says which options a stored evaluation was judged with.
sim::TrialOptions TrialOptionsFor(const ExperimentConfig& c, int generation, int individual);

}  // namespace evogait::experiment
