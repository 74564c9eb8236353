#include "evogait/experiment/experiment_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "evogait/common/error.h"

namespace evogait::experiment {
namespace {

nlohmann::json Demo() {
  return nlohmann::json::parse(R"({"name": "demo", "algorithm": "ga", "population_size": 20,
    "generations": 10, "seed": 7, "ga": {"tournament_size": 3, "crossover_rate": 0.9,
    "mutation_rate": 0.1, "elitism": 2}, "fitness": {"preset": "paper"},
    "trial": {"duration_s": 10}})");
}

std::string ErrorOf(const nlohmann::json& j) {
  try {
    ExperimentConfigFromJson(j);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    return e.what();
  }
  return "";
}

}  // namespace

// The documented example parses into the right fields.
TEST(ExperimentConfig, ParsesTheExample) {
  const ExperimentConfig c = ExperimentConfigFromJson(Demo());
  EXPECT_EQ(c.name, "demo");
  EXPECT_EQ(c.population_size, 20);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.ga.elitism, 2);
  EXPECT_EQ(c.trial.duration_s, 10.0);
  EXPECT_EQ(c.trial.fitness.preset, sim::FitnessPreset::kPaper);
  EXPECT_EQ(c.EvaluationsTotal(), 200);
}

// ToJson and back gives the same configuration (what the database stores).
TEST(ExperimentConfig, RoundTripsThroughJson) {
  auto j = Demo();
  j["fixed_genes"] = {{"frequency_hz", 1.0}};
  j["initial"] = "stance";
  const ExperimentConfig c = ExperimentConfigFromJson(j);
  const ExperimentConfig back = ExperimentConfigFromJson(ToJson(c));
  EXPECT_EQ(ToJson(back), ToJson(c));
  EXPECT_EQ(back.fixed_genes.at("frequency_hz"), 1.0);
}

// Every kind of bad input names its field.
TEST(ExperimentConfig, ErrorsNameTheField) {
  auto j = Demo();
  j["algorithm"] = "hillclimb";
  EXPECT_NE(ErrorOf(j).find("algorithm"), std::string::npos);
  j = Demo();
  j["populaton_size"] = 3;
  EXPECT_EQ(ErrorOf(j), "populaton_size: unknown field");
  j = Demo();
  j["ga"]["elitism"] = 20;
  EXPECT_NE(ErrorOf(j).find("ga.elitism"), std::string::npos);
  j = Demo();
  j["ga"]["mutation_rate"] = 1.5;
  EXPECT_NE(ErrorOf(j).find("ga.mutation_rate"), std::string::npos);
  j = Demo();
  j["trial"]["duration_s"] = "long";
  EXPECT_EQ(ErrorOf(j), "trial.duration_s: expected a number");
  j = Demo();
  j["fixed_genes"] = {{"toe_deg", 1.0}};
  EXPECT_EQ(ErrorOf(j), "fixed_genes.toe_deg: unknown gene");
  j = Demo();
  j["fixed_genes"] = {{"frequency_hz", 9.0}};
  EXPECT_NE(ErrorOf(j).find("fixed_genes.frequency_hz"), std::string::npos);
  j = Demo();
  j["initial_genomes"] = nlohmann::json::array({{{"frequency_hz", 1.0}}});
  EXPECT_NE(ErrorOf(j).find("initial_genomes[0]"), std::string::npos);
  j = Demo();
  j["seed"] = -1;
  EXPECT_EQ(ErrorOf(j), "seed: must be >= 0");
}

// A submission with robust conditions that writes a trial setting every condition replaces gets a
// note naming it (it decides only the nominal trial); without conditions, or for a setting no
// condition draws, there is nothing to say. Either way the configuration is valid.
TEST(ExperimentConfig, NotesNameSettingsThatRobustConditionsReplace) {
  auto j = Demo();
  j["trial"]["physics"] = {{"foot_friction", 0.6}, {"hard_stops", true}};
  EXPECT_TRUE(SubmissionNotes(j, ExperimentConfigFromJson(j)).empty());
  j["robust"] = {{"conditions", 2}};
  const auto notes = SubmissionNotes(j, ExperimentConfigFromJson(j));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(
      notes[0].rfind("trial.physics.foot_friction: every robust condition sets its own value", 0),
      0u)
      << notes[0];
  j["trial"]["physics"] = {{"gravity_mps2", 9.0}};
  EXPECT_TRUE(SubmissionNotes(j, ExperimentConfigFromJson(j)).empty());
}

// Limits protect the machine: population x generations is capped, and so is trial length.
TEST(ExperimentConfig, LimitsProtectTheMachine) {
  auto j = Demo();
  j["population_size"] = 1000;
  j["generations"] = 1000;
  EXPECT_NE(ErrorOf(j).find("exceed the limit"), std::string::npos);
  j = Demo();
  j["population_size"] = 0;
  EXPECT_NE(ErrorOf(j).find("population_size"), std::string::npos);
  j = Demo();
  j["trial"]["duration_s"] = 120;
  EXPECT_NE(ErrorOf(j).find("trial.duration_s"), std::string::npos);
}

// Fixed genes are fixed in the search space; the grid's planned size accounts for small grids.
TEST(ExperimentConfig, SearchSpaceAndPlannedEvaluations) {
  auto j = Demo();
  j["fixed_genes"] = {{"frequency_hz", 0.8}};
  const auto space = MakeSearchSpace(ExperimentConfigFromJson(j));
  ASSERT_EQ(space.size(), gait::kGeneCount);
  EXPECT_EQ(*space.dims[0].fixed, 0.8);
  EXPECT_FALSE(space.dims[1].fixed);
  j["algorithm"] = "grid";
  j["fixed_genes"] = {{"frequency_hz", 1.0},
                      {"hip_pitch_amplitude_deg", 0.0},
                      {"hip_pitch_offset_deg", -20.0},
                      {"knee_pitch_amplitude_deg", 0.0},
                      {"knee_pitch_phase_rad", 0.0},
                      {"knee_pitch_offset_deg", 40.0},
                      {"ankle_pitch_amplitude_deg", 0.0},
                      {"ankle_pitch_phase_rad", 0.0},
                      {"ankle_pitch_offset_deg", -20.0}};
  EXPECT_EQ(PlannedEvaluations(ExperimentConfigFromJson(j)), 100);  // swing amplitude levels
  j["algorithm"] = "ga";
  EXPECT_EQ(PlannedEvaluations(ExperimentConfigFromJson(j)), 200);
}

// The search treats every phase with period 2 pi: the knee phase's dimension spans one period
// (its Table I range spans two), so phi and phi + 2 pi, the same gait, are one point of the
// space, and a crossover of two nearby angles given a period apart stays near them.
TEST(ExperimentConfig, PhasesAreSearchedWithPeriodTwoPi) {
  const double two_pi = 2.0 * std::numbers::pi;
  auto j = Demo();
  j["fixed_genes"] = nlohmann::json::object();
  const auto space = MakeSearchSpace(ExperimentConfigFromJson(j));
  for (std::size_t d : {std::size_t{4}, std::size_t{7}}) {
    SCOPED_TRACE(space.dims[d].name);
    ASSERT_TRUE(space.dims[d].periodic);
    EXPECT_DOUBLE_EQ(space.dims[d].max - space.dims[d].min, two_pi);
  }
  evolve::Point a = space.Clamp(std::vector<double>(gait::kGeneCount, 0.0));
  evolve::Point b = a;
  a[4] = -0.1;
  b[4] = -0.1 + two_pi;  // the same knee phase, written in the other period
  EXPECT_NEAR(space.Clamp(b)[4], space.Clamp(a)[4], 1e-12);
  EXPECT_NEAR(space.ToUnit(space.Clamp(b))[4], space.ToUnit(space.Clamp(a))[4], 1e-12);
  // -0.1 and 0.1 + 2 pi, 0.2 rad apart as angles, are 0.2 / 2 pi apart in the unit interval,
  // where the GA's blend and CMA-ES's mean work; with the two-period span they were half of it
  // apart, and a blend of them anywhere in between.
  b[4] = 0.1 + two_pi;
  const double ua = space.ToUnit(space.Clamp(a))[4], ub = space.ToUnit(space.Clamp(b))[4];
  EXPECT_NEAR(std::fabs(ua - ub), 0.2 / two_pi, 1e-9);
}

// The frequency is searched in the experiment's range (0.5-2 Hz by default), with grid levels
// every 0.1 Hz; the range must sit inside Table I's and hold the fixed or initial frequencies.
TEST(ExperimentConfig, FrequencyRangeIsStatedPerExperiment) {
  auto j = Demo();
  j["fixed_genes"] = nlohmann::json::object();
  auto space = MakeSearchSpace(ExperimentConfigFromJson(j));
  EXPECT_EQ(space.dims[0].min, 0.5);
  EXPECT_EQ(space.dims[0].max, 2.0);
  EXPECT_EQ(space.dims[0].levels, 16);
  j["frequency_range_hz"] = {0.1, 2.5};
  space = MakeSearchSpace(ExperimentConfigFromJson(j));
  EXPECT_EQ(space.dims[0].levels, 25);
  EXPECT_EQ(ToJson(ExperimentConfigFromJson(j))["frequency_range_hz"], nlohmann::json({0.1, 2.5}));
  j["frequency_range_hz"] = {1.0, 3.0};
  EXPECT_NE(ErrorOf(j).find("frequency_range_hz: must be [min, max] with 0.1 <= min < max <= 2.5"),
            std::string::npos);
  j["frequency_range_hz"] = {1.0};
  EXPECT_EQ(ErrorOf(j), "frequency_range_hz: expected [min, max]");
  j = Demo();
  j["fixed_genes"] = {{"frequency_hz", 2.5}};
  EXPECT_NE(ErrorOf(j).find("outside frequency_range_hz [0.5, 2]"), std::string::npos);
}

// "nsga2" takes objectives from the indicators, each to maximise or minimise, with a
// reference point; bad objectives name their field.
TEST(ExperimentConfig, Nsga2Objectives) {
  auto j = Demo();
  j["algorithm"] = "nsga2";
  j["nsga2"] = {{"objectives",
                 {{{"indicator", "speed_mps"}, {"goal", "max"}},
                  {{"indicator", "cost_of_transport"}, {"goal", "min"}, {"reference", 3}}}}};
  const auto c = ExperimentConfigFromJson(j);
  ASSERT_EQ(c.nsga2.objectives.size(), 2u);
  EXPECT_TRUE(c.nsga2.objectives[0].maximise);
  EXPECT_FALSE(c.nsga2.objectives[1].maximise);
  EXPECT_EQ(c.nsga2.objectives[1].reference, 3.0);
  EXPECT_EQ(MakeOptimizer(c)->objective_count(), 2u);
  sim::TrialResult r;
  r.indicators.speed_mps = 0.25;
  r.indicators.cost_of_transport = 1.5;
  auto v = ObjectiveValueOf(c, r);
  EXPECT_EQ(v.objectives, (std::vector<double>{-0.25, 1.5}));
  EXPECT_EQ(v.violation, 0.0);
  r.indicators.fell = true;
  r.indicators.gait_time_s = 4.0;
  EXPECT_EQ(ObjectiveValueOf(c, r).violation, 6.0);  // 10 s trial, 4 s walked
  EXPECT_EQ(ObjectiveReference(c), (std::vector<double>{-0.0, 3.0}));
  EXPECT_EQ(ExperimentConfigFromJson(ToJson(c)).nsga2.objectives[1].reference, 3.0);
  j["nsga2"]["objectives"][1]["goal"] = "lowest";
  EXPECT_EQ(ErrorOf(j), "nsga2.objectives[1].goal: must be \"max\" or \"min\"");
  j["nsga2"]["objectives"][1] = {{"indicator", "speed_mps"}};
  EXPECT_NE(ErrorOf(j).find("twice"), std::string::npos);
  j["nsga2"]["objectives"][1] = {{"indicator", "fitness"}};
  EXPECT_NE(ErrorOf(j).find("is not an indicator"), std::string::npos);
  j["nsga2"]["objectives"] = nlohmann::json::array();
  EXPECT_NE(ErrorOf(j).find("1 to 6 objectives"), std::string::npos);
}

// Trial seeds differ per individual and generation and are a pure function of their inputs.
TEST(ExperimentConfig, TrialSeedsAreDistinctAndStable) {
  EXPECT_EQ(TrialSeed(7, 3, 4), TrialSeed(7, 3, 4));
  EXPECT_NE(TrialSeed(7, 3, 4), TrialSeed(7, 4, 3));
  EXPECT_NE(TrialSeed(7, 3, 4), TrialSeed(8, 3, 4));
}

// The stance initial population starts from the neutral standing stance.
TEST(ExperimentConfig, StanceSeedsTheFirstPopulation) {
  auto j = Demo();
  j["initial"] = "stance";
  j["fixed_genes"] = nlohmann::json::object();  // every gene free, so the stance is unchanged
  auto opt = MakeOptimizer(ExperimentConfigFromJson(j));
  const auto first = opt->Ask();
  const auto stance = gait::ToVector(StanceGenome());
  EXPECT_EQ(first[0], std::vector<double>(stance.begin(), stance.end()));
}

// fuzz/experiment_config_fuzz: with the frequency free and a frequency range without the stance's
// 1 Hz, the stance seeded the first population outside the search space, and the optimiser an
// accepted configuration asks for refused it. The stance takes a frequency of the range.
TEST(ExperimentConfig, TheStanceSeedsAFrequencyRangeWithoutOneHertz) {
  const auto c = ExperimentConfigFromJson(nlohmann::json::parse(
      R"({"algorithm": "nsga2", "population_size": 4, "fixed_genes": {}, "frequency_range_hz": [1.5, 2.5]})"));
  const auto first = MakeOptimizer(c)->Ask();
  auto stance = gait::ToVector(StanceGenome());
  stance[0] = 1.5;  // frequency_hz, the nearest in the range
  EXPECT_EQ(first[0], std::vector<double>(stance.begin(), stance.end()));
}

// CMA-ES with every gene fixed has nothing to search: refused when submitted, not when the
// evolution service makes its optimiser.
TEST(ExperimentConfig, CmaesNeedsAFreeGene) {
  auto j = Demo();
  j["algorithm"] = "cmaes";
  j["fixed_genes"] = nlohmann::json::object();
  for (const auto& spec : gait::GeneSpecs())  // the open-loop model holds the feedback gains
    if (!spec.feedback) j["fixed_genes"][std::string(spec.key)] = (spec.min + spec.max) / 2;
  j["frequency_range_hz"] = {0.5, 2.5};
  EXPECT_NE(ErrorOf(j).find("fixed_genes: cmaes needs at least one gene that is not fixed"), std::string::npos);
  j["fixed_genes"].erase("swing_amplitude");
  EXPECT_NO_THROW(MakeOptimizer(ExperimentConfigFromJson(j)));
}

// A robust condition must be a valid trial of the experiment: a condition's time step longer
// than the control period, MuJoCo conditions with the constraint servo, or a gain spread that
// takes the servo gain out of its range made every evaluation fail; they are refused when
// submitted.
TEST(ExperimentConfig, RobustConditionsMustBeValidTrials) {
  auto j = Demo();
  j["robust"] = {{"conditions", 2}};
  j["trial"] = {{"servo", {{"control_rate_hz", 1000}}}, {"physics", {{"time_step_s", 0.001}}}};
  EXPECT_NE(ErrorOf(j).find("robust.ranges: a condition at a time step of 0.002 s is not a valid trial: "
                            "trial.servo.control_rate_hz"),
            std::string::npos);
  j["robust"]["ranges"] = {{"time_steps_s", {0.001}}};
  EXPECT_EQ(ErrorOf(j), "");
  j["trial"] = {{"servo", {{"mode", "constraint"}}}};
  j["robust"]["ranges"] = {{"engines", {"bullet", "mujoco"}}};
  EXPECT_NE(ErrorOf(j).find("in mujoco is not a valid trial: trial.servo.model"), std::string::npos);
  j["trial"] = {{"servo", {{"position_gain_per_s", 0.12}}}};
  j["robust"]["ranges"] = {{"servo_gain_spread", 0.5}};
  EXPECT_NE(ErrorOf(j).find("trial.servo.position_gain_per_s"), std::string::npos);
  j["robust"]["conditions"] = 0;  // no conditions: the ranges are not used
  EXPECT_EQ(ErrorOf(j), "");
}

// The defaults a new user gets with {"name": "first"} are the documented ones that learn: the
// stance-seeded population, the upright fitness, mutation rate 0.2, the frequency fixed at
// 2 Hz; a given fixed_genes replaces the default set, and a given trial or fitness section
// keeps the defaults it does not mention.
TEST(ExperimentConfig, DefaultsThatLearn) {
  const auto c = ExperimentConfigFromJson({{"name", "first"}});
  EXPECT_EQ(c.initial, "stance");
  EXPECT_EQ(c.trial.fitness.preset, sim::FitnessPreset::kUpright);
  EXPECT_EQ(c.ga.mutation_rate, 0.2);
  EXPECT_EQ(c.fixed_genes, (std::map<std::string, double>{{"frequency_hz", 2.0}}));
  auto opt = MakeOptimizer(c);
  for (const auto& p : opt->Ask()) EXPECT_EQ(p[0], 2.0);  // frequency_hz is gene 0
  const auto free =
      ExperimentConfigFromJson({{"name", "free"}, {"fixed_genes", nlohmann::json::object()}});
  EXPECT_TRUE(free.fixed_genes.empty());
  const auto other =
      ExperimentConfigFromJson({{"name", "o"}, {"fixed_genes", {{"swing_amplitude", 0}}}});
  EXPECT_EQ(other.fixed_genes, (std::map<std::string, double>{{"swing_amplitude", 0.0}}));
  const auto trial = ExperimentConfigFromJson({{"name", "t"}, {"trial", {{"duration_s", 5}}}});
  EXPECT_EQ(trial.trial.fitness.preset, sim::FitnessPreset::kUpright);
  EXPECT_EQ(trial.trial.duration_s, 5.0);
  const auto weights = ExperimentConfigFromJson({{"name", "w"}, {"fitness", {{"slip_weight", 1}}}});
  EXPECT_EQ(weights.trial.fitness.preset, sim::FitnessPreset::kUpright);
  EXPECT_EQ(weights.trial.fitness.slip_weight, 1.0);
  // The stored form carries every default explicitly, so a stored experiment replays the same
  // even if the defaults change later.
  const auto stored = ToJson(c);
  EXPECT_EQ(stored["initial"], "stance");
  EXPECT_EQ(stored["fixed_genes"]["frequency_hz"], 2.0);
}

}  // namespace evogait::experiment

// Every experiment configuration committed under config/experiments loads and validates as is,
// so that the documents' "run it with --config" commands work.
TEST(ExperimentConfig, CommittedConfigurationsLoad) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(EVOGAIT_CONFIG_DIR) / "experiments")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    SCOPED_TRACE(entry.path().string());
    evogait::experiment::ExperimentConfig c;
    ASSERT_NO_THROW(
        c = evogait::experiment::ExperimentConfigFromJson(nlohmann::json::parse(ss.str())));
    // and none of them sets a trial field that its robust conditions would replace
    EXPECT_TRUE(evogait::experiment::SubmissionNotes(nlohmann::json::parse(ss.str()), c).empty());
    EXPECT_FALSE(c.name.empty());
    ++n;
  }
  EXPECT_GE(n, 9);  // demo, robust, robust-from-fast, transfer, transfer-fast, three straight-*, converged
}
