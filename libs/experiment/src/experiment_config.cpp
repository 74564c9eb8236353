#include "evogait/experiment/experiment_config.h"

#include <algorithm>
#include <cmath>

#include "evogait/common/error.h"
#include "evogait/sim/indicator_table.h"
#include "evogait/common/hash.h"
#include "evogait/common/fields_json.h"

namespace evogait::experiment {

long long ExperimentConfig::EvaluationsTotal() const {
  return static_cast<long long>(population_size) * generations;
}

gait::Genome StanceGenome() {
  gait::Genome g;  // the defaults are the neutral posture with zero amplitudes
  return g;
}

std::uint64_t TrialSeed(std::uint64_t experiment_seed, int generation, int individual) {
  return SplitMix64(experiment_seed ^ (static_cast<std::uint64_t>(generation) << 32) ^
                    static_cast<std::uint64_t>(static_cast<std::uint32_t>(individual)));
}

sim::TrialOptions TrialOptionsFor(const ExperimentConfig& c, int generation, int individual) {
  sim::TrialOptions o = c.trial;
  o.seed = TrialSeed(c.seed, generation, individual);
  return o;
}

void Validate(const ExperimentConfig& c) {
  fields::Check(c, "");
  if (c.EvaluationsTotal() > kMaxEvaluations)
    ThrowInvalid("population_size x generations: " + std::to_string(c.EvaluationsTotal()) +
                 " evaluations exceed the limit of " + std::to_string(kMaxEvaluations));
  // The optimisers' validators name their fields with the section ("ga.elitism", ...).
  if (c.algorithm == "ga") c.ga.Validate(c.population_size);
  if (c.algorithm == "nsga2") {
    c.nsga2.options.Validate();
    if (c.population_size < 2) ThrowInvalid("population_size: nsga2 needs at least 2");
  }
  if (c.nsga2.objectives.empty() || c.nsga2.objectives.size() > 6)
    ThrowInvalid("nsga2.objectives: give 1 to 6 objectives");
  for (std::size_t i = 0; i < c.nsga2.objectives.size(); ++i) {
    const auto& o = c.nsga2.objectives[i];
    const std::string path = "nsga2.objectives[" + std::to_string(i) + "]";
    const auto* spec = sim::FindIndicator(o.indicator);
    if (!spec || o.indicator == "fitness" || o.indicator == "fell")
      ThrowInvalid(path + ".indicator: \"" + o.indicator + "\" is not an indicator (see sim::kIndicators; not fell or fitness)");
    if (!std::isfinite(o.reference)) ThrowInvalid(path + ".reference: must be a finite number");
    for (std::size_t k = 0; k < i; ++k)
      if (c.nsga2.objectives[k].indicator == o.indicator) ThrowInvalid(path + ".indicator: \"" + o.indicator + "\" twice");
  }
  if (c.algorithm == "cmaes") {
    c.cmaes.Validate();
    if (c.population_size < 2) ThrowInvalid("population_size: cmaes needs at least 2");
  }
  {
    const auto& f = gait::GeneSpecs()[0];  // frequency_hz
    const auto [lo, hi] = c.frequency_range_hz;
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo < f.min || hi > f.max || !(lo < hi))
      ThrowInvalid("frequency_range_hz: must be [min, max] with " + FormatNumber(f.min) + " <= min < max <= " +
                   FormatNumber(f.max));
    auto it = c.fixed_genes.find("frequency_hz");
    if (it != c.fixed_genes.end() && std::isfinite(it->second) && (it->second < lo || it->second > hi))
      ThrowInvalid("fixed_genes.frequency_hz: outside frequency_range_hz [" + FormatNumber(lo) + ", " + FormatNumber(hi) +
                   "]");
    for (std::size_t i = 0; i < c.initial_genomes.size(); ++i) {
      const double g = c.initial_genomes[i].frequency_hz;
      if (g < lo || g > hi)
        ThrowInvalid("initial_genomes[" + std::to_string(i) + "].frequency_hz: " + FormatNumber(g) +
                     " is outside frequency_range_hz [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
    }
  }
  for (const auto& [key, value] : c.fixed_genes) {
    const gait::GeneSpec* it = gait::FindGene(key);
    if (!it) ThrowInvalid("fixed_genes." + key + ": unknown gene");
    if (!std::isfinite(value) || value < it->min || value > it->max)
      ThrowInvalid("fixed_genes." + key + ": outside [" + FormatNumber(it->min) + ", " + FormatNumber(it->max) + "]");
    if (it->feedback && c.gait_model == gait::GaitModel::kCpg)
      ThrowInvalid("fixed_genes." + key + ": a gain of the feedback model; give \"gait_model\": \"cpg-feedback\"");
  }
  if (c.gait_model == gait::GaitModel::kCpg) {
    for (std::size_t i = 0; i < c.initial_genomes.size(); ++i)
      if (gait::ClosedLoop(c.initial_genomes[i]))
        ThrowInvalid("initial_genomes[" + std::to_string(i) +
                     "]: has feedback gains; the open-loop model holds them at 0 (give \"gait_model\": \"cpg-feedback\")");
  }
  if (c.algorithm == "cmaes" && MakeSearchSpace(c).FreeDims().empty())
    ThrowInvalid("fixed_genes: cmaes needs at least one gene that is not fixed");
  if (static_cast<int>(c.initial_genomes.size()) > c.population_size)
    ThrowInvalid("initial_genomes: more genomes than population_size");
  for (std::size_t i = 0; i < c.initial_genomes.size(); ++i) {
    try {
      gait::Validate(c.initial_genomes[i]);
    } catch (const Error& e) {
      throw Error(e.code(), "initial_genomes[" + std::to_string(i) + "]." + e.what());
    }
  }
  sim::Validate(c.trial);
  sim::Validate(c.robust.ranges, "robust.ranges");
  if (c.robust.conditions > 0) sim::ValidateConditions(c.trial, c.robust.ranges, "robust.ranges");
  if (c.robust.conditions * c.EvaluationsTotal() > 4 * kMaxEvaluations)
    ThrowInvalid("robust.conditions: " + std::to_string(c.robust.conditions * c.EvaluationsTotal()) +
                 " trials exceed the limit of " + std::to_string(4 * kMaxEvaluations));
  if (c.trial.duration_s > kMaxTrialDurationS)
    ThrowInvalid("trial.duration_s: at most " + std::to_string(static_cast<int>(kMaxTrialDurationS)) + " s per trial");
}

std::vector<std::string> SubmissionNotes(const nlohmann::json& submitted,
                                         const ExperimentConfig& c) {
  std::vector<std::string> notes;
  if (c.robust.conditions == 0 || !submitted.is_object() || !submitted.contains("trial"))
    return notes;
  for (const auto& field : sim::SettingsConditionsReplace(submitted["trial"], c.robust.ranges))
    notes.push_back(
        "trial." + field +
        ": every robust condition sets its own value (robust.ranges), so this setting decides only "
        "the nominal trial (crosschecks, replays)");
  return notes;
}

ExperimentConfig ExperimentConfigFromJson(const nlohmann::json& j) {
  if (j.is_object() && j.contains("fitness") && j.contains("trial") && j["trial"].is_object() &&
      j["trial"].contains("fitness"))
    ThrowInvalid("fitness: given both at the top level and in trial");
  ExperimentConfig c;
  fields::Read(j, "", c);
  Validate(c);
  return c;
}

nlohmann::json ToJson(const ExperimentConfig& c) {
  nlohmann::json j = fields::Write(c);
  j["trial"].erase("fitness");  // written once, at the top level
  return j;
}

void FixedGenesCodec::Read(const nlohmann::json& j, const std::string& path, std::map<std::string, double>& x) {
  if (!j.is_object()) ThrowInvalid(path + ": expected a JSON object");
  x.clear();  // the given set replaces the default one
  for (const auto& item : j.items()) x[item.key()] = ReadNumber(j, item.key(), path);
}

nlohmann::json FixedGenesCodec::Write(const std::map<std::string, double>& x) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : x) j[k] = v;
  return j;
}

nlohmann::json FixedGenesCodec::Schema(const std::map<std::string, double>& x) {
  nlohmann::json genes = gait::GenomeSchema()["properties"];
  return {{"type", "object"}, {"additionalProperties", false}, {"properties", genes}, {"default", Write(x)}};
}

void FrequencyRangeCodec::Read(const nlohmann::json& j, const std::string& path, std::array<double, 2>& x) {
  nlohmann::json holder = {{"v", j}};
  std::vector<double> range;
  ReadOptionalNumberArray(holder, "v", "", range);
  if (range.size() != 2) ThrowInvalid(path + ": expected [min, max]");
  x = {range[0], range[1]};
}

nlohmann::json FrequencyRangeCodec::Write(const std::array<double, 2>& x) { return {x[0], x[1]}; }

nlohmann::json FrequencyRangeCodec::Schema(const std::array<double, 2>& x) {
  const auto& f = gait::GeneSpecs()[0];
  return {{"type", "array"},
          {"items", {{"type", "number"}, {"minimum", f.min}, {"maximum", f.max}}},
          {"minItems", 2},
          {"maxItems", 2},
          {"default", Write(x)}};
}

void GenomesCodec::Read(const nlohmann::json& a, const std::string& path, std::vector<gait::Genome>& x) {
  if (!a.is_array()) ThrowInvalid(path + ": expected an array of genomes");
  x.clear();
  for (std::size_t i = 0; i < a.size(); ++i) x.push_back(gait::GenomeFromJson(a[i], path + "[" + std::to_string(i) + "]"));
}

nlohmann::json GenomesCodec::Write(const std::vector<gait::Genome>& x) {
  nlohmann::json genomes = nlohmann::json::array();
  for (const auto& g : x) genomes.push_back(gait::ToJson(g));
  return genomes;
}

nlohmann::json GenomesCodec::Schema(const std::vector<gait::Genome>& x) {
  return {{"type", "array"}, {"items", gait::GenomeSchema()}, {"default", Write(x)}};
}

void ObjectivesCodec::Read(const nlohmann::json& a, const std::string& path, std::vector<Objective>& x) {
  if (!a.is_array()) ThrowInvalid(path + ": expected an array of objectives");
  x.clear();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    RequireObjectWithKeys(a[i], p, {"indicator", "goal", "reference"});
    Objective o;
    std::string goal = "max";
    ReadOptionalString(a[i], "indicator", p, o.indicator);
    ReadOptionalString(a[i], "goal", p, goal);
    if (goal != "max" && goal != "min") ThrowInvalid(p + ".goal: must be \"max\" or \"min\"");
    o.maximise = goal == "max";
    o.reference = o.maximise ? 0.0 : 1.0;
    ReadOptionalNumber(a[i], "reference", p, o.reference);
    x.push_back(o);
  }
}

nlohmann::json ObjectivesCodec::Write(const std::vector<Objective>& x) {
  nlohmann::json objectives = nlohmann::json::array();
  for (const auto& o : x)
    objectives.push_back({{"indicator", o.indicator}, {"goal", o.maximise ? "max" : "min"}, {"reference", o.reference}});
  return objectives;
}

nlohmann::json ObjectivesCodec::Schema(const std::vector<Objective>& x) {
  nlohmann::json names = nlohmann::json::array();
  for (const auto& spec : sim::kIndicators)
    if (spec.name != "fitness" && spec.name != "fell") names.push_back(spec.name);
  nlohmann::json item = {
      {"type", "object"},
      {"additionalProperties", false},
      {"properties",
       {{"indicator", {{"type", "string"}, {"enum", names}, {"description", "The indicator (not fell or fitness)."}}},
        {"goal", {{"type", "string"}, {"enum", {"max", "min"}}, {"default", "max"}}},
        {"reference", {{"type", "number"}, {"description", "Default: 0 for max, 1 for min."}}}}}};
  return {{"type", "array"}, {"items", item}, {"minItems", 1}, {"maxItems", 6}, {"default", Write(x)}};
}

evolve::ObjectiveValue ObjectiveValueOf(const ExperimentConfig& c, const sim::TrialResult& r) {
  evolve::ObjectiveValue v;
  for (const auto& o : c.nsga2.objectives) {
    const double x = sim::FindIndicator(o.indicator)->get(r);
    v.objectives.push_back(o.maximise ? -x : x);
  }
  if (r.indicators.fell) v.violation = std::max(1e-6, c.trial.duration_s - r.indicators.gait_time_s);
  return v;
}

std::vector<double> ObjectiveReference(const ExperimentConfig& c) {
  std::vector<double> ref;
  for (const auto& o : c.nsga2.objectives) ref.push_back(o.maximise ? -o.reference : o.reference);
  return ref;
}

long long PlannedEvaluations(const ExperimentConfig& c) {
  if (c.algorithm != "grid") return c.EvaluationsTotal();
  const std::uint64_t points = MakeSearchSpace(c).GridPointCount();
  return points < static_cast<std::uint64_t>(c.EvaluationsTotal()) ? static_cast<long long>(points)
                                                                  : c.EvaluationsTotal();
}

evolve::SearchSpace MakeSearchSpace(const ExperimentConfig& c) {
  evolve::SearchSpace space;
  for (const auto& s : gait::GeneSpecs()) {
    evolve::Dimension d;
    d.name = std::string(s.key);
    d.min = s.SearchMin();  // a phase: one period, so that phi and phi + 2 pi are one point
    d.max = s.SearchMax();
    d.levels = s.levels;
    d.periodic = s.periodic;
    if (d.name == "frequency_hz") {  // the experiment's range, grid levels every 0.1 Hz
      d.min = c.frequency_range_hz[0];
      d.max = c.frequency_range_hz[1];
      d.levels = std::max(2, static_cast<int>(std::lround((d.max - d.min) / 0.1)) + 1);
    }
    auto it = c.fixed_genes.find(d.name);
    if (it != c.fixed_genes.end()) d.fixed = it->second;  // kept as given (a phase: any angle)
    if (s.feedback && c.gait_model == gait::GaitModel::kCpg) d.fixed = 0.0;  // the open-loop CPG
    space.dims.push_back(d);
  }
  space.Validate();
  return space;
}

std::unique_ptr<evolve::Optimizer> MakeOptimizer(const ExperimentConfig& c) {
  const evolve::SearchSpace space = MakeSearchSpace(c);
  evolve::OptimizerOptions o;
  o.seed = c.seed;
  o.population_size = c.population_size;
  o.snap_to_levels = c.snap_to_levels;
  o.initial_spread = c.initial_spread;
  for (const auto& g : c.initial_genomes) {
    const auto v = gait::ToVector(g);
    o.initial_points.emplace_back(v.begin(), v.end());
  }
  if (c.initial == "stance" && static_cast<int>(o.initial_points.size()) < c.population_size) {
    // The stance is the same posture at any frequency: give it one the search space has (a
    // fixed frequency is set by the optimiser).
    gait::Genome stance = StanceGenome();
    stance.frequency_hz = std::clamp(stance.frequency_hz, c.frequency_range_hz[0], c.frequency_range_hz[1]);
    const auto v = gait::ToVector(stance);
    o.initial_points.emplace_back(v.begin(), v.end());
  }
  o.Validate(space);
  if (c.algorithm == "ga") return evolve::MakeGa(space, o, c.ga);
  if (c.algorithm == "cmaes") return evolve::MakeCmaes(space, o, c.cmaes);
  if (c.algorithm == "random") return evolve::MakeRandomSearch(space, o);
  if (c.algorithm == "nsga2") return evolve::MakeNsga2(space, o, c.nsga2.options, c.nsga2.objectives.size());
  return evolve::MakeGridSearch(space, o);
}

}  // namespace evogait::experiment
