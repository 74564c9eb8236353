#include "evogait/sim/conditions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "evogait/common/error.h"

namespace evogait::sim {

// The sampler is seeded: same seed same conditions, other seed other conditions.
TEST(Conditions, SamplerIsSeeded) {
  const ConditionRanges r;
  const auto a = SampleConditions(r, 8, 42, ConditionStream::kEvolution, 11, 10.0);
  const auto b = SampleConditions(r, 8, 42, ConditionStream::kEvolution, 11, 10.0);
  const auto c = SampleConditions(r, 8, 43, ConditionStream::kEvolution, 11, 10.0);
  ASSERT_EQ(a.size(), 8u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(ToJson(a[i]), ToJson(b[i]));
  EXPECT_NE(ToJson(a[0]), ToJson(c[0]));
  EXPECT_NE(ToJson(a[0]), ToJson(a[1]));
}

// Every sampled value lies in its range, and the discrete choices all occur.
TEST(Conditions, SamplesStayInRange) {
  const ConditionRanges r;
  std::set<double> steps;
  std::set<int> iterations;
  for (const auto& c : SampleConditions(r, 400, 7, ConditionStream::kEvolution, 11, 10.0)) {
    steps.insert(c.time_step_s);
    iterations.insert(c.solver_iterations);
    EXPECT_GE(c.foot_friction, 0.5);  // docs/concepts/engines.md, "Friction"
    EXPECT_LE(c.foot_friction, 1.0);
    EXPECT_GE(c.servo_gain_scale, 0.7);
    EXPECT_LE(c.servo_gain_scale, 1.3);
    ASSERT_EQ(c.body_mass_scale.size(), 11u);
    for (double m : c.body_mass_scale) {
      EXPECT_GE(m, 0.9);
      EXPECT_LE(m, 1.1);
    }
    EXPECT_GE(c.push_impulse_n_s, 0.0);
    EXPECT_LE(c.push_impulse_n_s, 1.0);
    EXPECT_GE(c.push_time_s, 2.0);
    EXPECT_LE(c.push_time_s, 9.0);
    EXPECT_LE(std::fabs(c.slope_deg), 2.0);
  }
  EXPECT_EQ(steps, (std::set<double>{0.001, 0.002}));
  EXPECT_EQ(iterations, (std::set<int>{10, 20}));
}

// Validation conditions never come from the seeds the evolution uses: over a thousand trial
// seeds and a thousand validation seeds, no condition seed is shared.
TEST(Conditions, ValidationNeverReusesEvolutionSeeds) {
  std::set<std::uint64_t> evolution;
  for (std::uint64_t s = 0; s < 1000; ++s)
    for (int i = 0; i < 8; ++i) evolution.insert(ConditionSeed(s, ConditionStream::kEvolution, i));
  for (std::uint64_t s = 0; s < 1000; ++s)
    for (int i = 0; i < 50; ++i) EXPECT_EQ(evolution.count(ConditionSeed(s, ConditionStream::kValidation, i)), 0u);
}

// Apply sets the condition's physics and scales the nominal servo gain.
TEST(Conditions, ApplySetsTheTrialOptions) {
  TrialOptions base;
  base.servo.position_gain_per_s = 40.0;
  Condition c;
  c.time_step_s = 0.001;
  c.solver_iterations = 20;
  c.foot_friction = 0.65;
  c.servo_gain_scale = 1.25;
  c.slope_deg = -1.5;
  c.push_impulse_n_s = 0.5;
  const TrialOptions o = Apply(base, c);
  EXPECT_EQ(o.physics.time_step_s, 0.001);
  EXPECT_EQ(o.physics.solver_iterations, 20);
  EXPECT_EQ(o.physics.foot_friction, 0.65);
  EXPECT_EQ(o.servo.position_gain_per_s, 50.0);
  EXPECT_EQ(o.physics.slope_deg, -1.5);
  EXPECT_EQ(o.physics.push_impulse_n_s, 0.5);
  EXPECT_NO_THROW(Validate(o));
}

// Conditions keep the trial's engine unless the ranges name engines; then they take them in turn.
TEST(Conditions, EnginesAlternateOnlyWhenAsked) {
  TrialOptions base;
  base.engine = EngineKind::kMujoco;
  const ConditionRanges plain;
  for (const auto& c : SampleConditions(plain, 3, 5, ConditionStream::kValidation, 11, 10.0)) {
    EXPECT_FALSE(c.engine.has_value());
    EXPECT_EQ(Apply(base, c).engine, EngineKind::kMujoco);
  }
  ConditionRanges both;
  both.engines = {EngineKind::kBullet, EngineKind::kMujoco};
  const auto cs = SampleConditions(both, 4, 5, ConditionStream::kEvolution, 11, 10.0);
  EXPECT_EQ(Apply(base, cs[0]).engine, EngineKind::kBullet);
  EXPECT_EQ(Apply(base, cs[1]).engine, EngineKind::kMujoco);
  EXPECT_EQ(Apply(base, cs[2]).engine, EngineKind::kBullet);
  EXPECT_EQ(ToJson(cs[1])["engine"], "mujoco");
  // The other items are drawn as without engines: the streams do not depend on them.
  const auto same = SampleConditions(plain, 4, 5, ConditionStream::kEvolution, 11, 10.0);
  EXPECT_EQ(cs[3].foot_friction, same[3].foot_friction);
}

// Worst case is the minimum; mean minus k standard deviations, floored at zero.
TEST(Aggregate, WorstAndMeanMinusKStd) {
  const std::vector<double> f = {0.3, 0.1, 0.2};
  EXPECT_EQ(AggregateFitness(f, Aggregate::kWorst, 1.0), 0.1);
  const double sd = std::sqrt((0.01 + 0.01 + 0.0) / 3.0);
  EXPECT_NEAR(AggregateFitness(f, Aggregate::kMeanMinusKStd, 1.0), 0.2 - sd, 1e-12);
  EXPECT_NEAR(AggregateFitness(f, Aggregate::kMeanMinusKStd, 0.0), 0.2, 1e-12);
  EXPECT_EQ(AggregateFitness({0.0, 1.0}, Aggregate::kMeanMinusKStd, 5.0), 0.0);
  EXPECT_EQ(AggregateFitness({}, Aggregate::kWorst, 1.0), 0.0);
}

// Robust options parse from JSON and reject bad values by name.
TEST(RobustOptions, JsonAndErrors) {
  const auto r = RobustOptionsFromJson(nlohmann::json::parse(R"({"conditions": 4, "aggregate": "mean_minus_k_std",
    "k": 0.5, "ranges": {"time_steps_s": [0.002], "push_max_n_s": 0}})"), "robust");
  EXPECT_EQ(r.conditions, 4);
  EXPECT_EQ(r.aggregate, Aggregate::kMeanMinusKStd);
  EXPECT_EQ(r.ranges.time_steps_s, std::vector<double>{0.002});
  EXPECT_EQ(RobustOptionsFromJson(ToJson(r), "robust").k, 0.5);
  try {
    RobustOptionsFromJson(nlohmann::json::parse(R"({"aggregate": "median"})"), "robust");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robust.aggregate"), std::string::npos);
  }
  EXPECT_THROW(RobustOptionsFromJson(nlohmann::json::parse(R"({"ranges": {"mass_spread": 0.9}})"), "robust"), Error);
}

// Ranges alone (validate --ranges): keys left out keep their defaults, a bad value or an unknown
// key names its path.
TEST(ConditionRanges, JsonKeepsDefaultsAndNamesErrors) {
  const auto r = ConditionRangesFromJson(
      nlohmann::json::parse(
          R"({"time_steps_s": [0.0005], "solver_iterations": [50], "engines": ["mujoco"]})"),
      "ranges");
  EXPECT_EQ(r.time_steps_s, std::vector<double>{0.0005});
  EXPECT_EQ(r.solver_iterations, std::vector<int>{50});
  ASSERT_EQ(r.engines.size(), 1u);
  EXPECT_EQ(r.engines[0], EngineKind::kMujoco);
  EXPECT_EQ(r.foot_friction_min, ConditionRanges{}.foot_friction_min);
  for (const char* bad : {R"({"solver_iterations": [0]})", R"({"time_step_s": [0.001]})",
                          R"({"engines": "bullet"})"}) {
    try {
      ConditionRangesFromJson(nlohmann::json::parse(bad), "ranges");
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("ranges."), std::string::npos) << e.what();
    }
  }
}

// The settings a trial JSON writes that every condition replaces are named, whatever their value
// (a default written out counts too), and the engine only when the ranges name engines.
TEST(Conditions, SettingsConditionsReplaceNamesWhatIsWritten) {
  ConditionRanges r;
  EXPECT_TRUE(SettingsConditionsReplace(nlohmann::json::parse(R"({"duration_s": 3, "engine": "mujoco"})"), r).empty());
  EXPECT_TRUE(SettingsConditionsReplace(nlohmann::json::parse(R"({"physics": {"gravity_mps2": 9}})"), r).empty());
  EXPECT_EQ(SettingsConditionsReplace(
                nlohmann::json::parse(R"({"physics": {"solver_iterations": 10, "slope_deg": 1, "hard_stops": false}})"), r),
            (std::vector<std::string>{"physics.solver_iterations", "physics.slope_deg"}));
  r.engines = {EngineKind::kBullet, EngineKind::kMujoco};
  EXPECT_EQ(SettingsConditionsReplace(nlohmann::json::parse(R"({"engine": "mujoco"})"), r),
            std::vector<std::string>{"engine"});
  EXPECT_TRUE(SettingsConditionsReplace(nlohmann::json::array(), r).empty());
}

// Quantiles interpolate linearly.
TEST(Quantile, Interpolates) {
  EXPECT_EQ(Quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_NEAR(Quantile({0, 10}, 0.1), 1.0, 1e-12);
  EXPECT_EQ(Quantile({}, 0.5), 0.0);
}

// Trials on the nao-dc servo also draw its parameters, each within its range, from a stream of
// their own: every other item is the same draw as without them, and the other servos' conditions
// are unchanged.
TEST(Conditions, TheNaoDcServosItemsAreDrawnOnTheirOwnStream) {
  const ConditionRanges r;
  const auto plain = SampleConditions(r, 50, 9, ConditionStream::kValidation, 11, 10.0);
  const auto dc = SampleConditions(r, 50, 9, ConditionStream::kValidation, 11, 10.0, true);
  std::set<double> delays;
  for (std::size_t i = 0; i < dc.size(); ++i) {
    EXPECT_FALSE(plain[i].actuator.has_value());
    ASSERT_TRUE(dc[i].actuator.has_value());
    nlohmann::json without = ToJson(dc[i]);
    without.erase("actuator");
    EXPECT_EQ(without, ToJson(plain[i]));
    const ActuatorDraw& d = *dc[i].actuator;
    EXPECT_GE(d.transport_delay_s, 0.005);
    EXPECT_LE(d.transport_delay_s, 0.02);
    EXPECT_GE(d.backlash_deg, 0.5);
    EXPECT_LE(d.backlash_deg, 1.5);
    EXPECT_GE(d.gearbox_efficiency, 0.6);
    EXPECT_LE(d.gearbox_efficiency, 0.8);
    EXPECT_GE(d.rotor_inertia_scale, 0.65);
    EXPECT_LE(d.rotor_inertia_scale, 1.35);
    ASSERT_EQ(d.calibration_offsets_deg.size(), 12u);
    for (double o : d.calibration_offsets_deg) EXPECT_LE(std::fabs(o), 1.0);
    delays.insert(d.transport_delay_s);
  }
  EXPECT_EQ(delays.size(), dc.size());  // drawn, not one value

  // Applied to a nao-dc trial only.
  TrialOptions base;
  base.servo.model = ServoModel::kNaoDc;
  const TrialOptions o = Apply(base, dc[0]);
  EXPECT_EQ(o.servo.transport_delay_s, dc[0].actuator->transport_delay_s);
  EXPECT_EQ(o.servo.backlash_deg, dc[0].actuator->backlash_deg);
  EXPECT_EQ(o.servo.calibration_offsets_deg, dc[0].actuator->calibration_offsets_deg);
  EXPECT_NO_THROW(Validate(o));
  const TrialOptions ideal = Apply(TrialOptions{}, dc[0]);
  EXPECT_EQ(ideal.servo.transport_delay_s, 0.0);
  // What validate says it drew.
  const auto items = DrawnItems(base, r);
  EXPECT_NE(std::find(items.begin(), items.end(), "backlash_deg"), items.end());
  const auto ideal_items = DrawnItems(TrialOptions{}, r);
  EXPECT_EQ(std::find(ideal_items.begin(), ideal_items.end(), "backlash_deg"), ideal_items.end());
  // A range upside down is refused, naming it.
  ConditionRanges bad;
  bad.actuator.backlash_deg_min = 2.0;
  try {
    Validate(bad, "robust.ranges");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robust.ranges.actuator.backlash_deg_min"), std::string::npos) << e.what();
  }
}

}  // namespace evogait::sim
