// Perturbed trial conditions for robust evaluation (pure: no physics). A gait that only works
// at one physics step, one friction or one servo gain is an artefact of the simulator; a gait a
// real Nao can use must survive all of these (docs/concepts/robust-scoring.md). The conditions are drawn
// from seeded streams and applied to trial options; robust.h runs the trials.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evogait/sim/options.h"

namespace evogait::sim {

// How the Nao's hardware is drawn, the "nao-dc" servo's parameters and the inertial unit's (docs/notes/actuator-sources.md §7 gives the
// ranges' sources): each uniform on [min, max], the rotor inertia times U(1 - s, 1 + s), every
// leg joint's calibration offset U(-max, max). Drawn only for trials on that servo, from a
// stream of their own, so the other items are the same draws as without them.
struct ActuatorRanges {
  double transport_delay_s_min = 0.005, transport_delay_s_max = 0.02;
  double backlash_deg_min = 0.5, backlash_deg_max = 1.5;
  double coulomb_friction_n_m_min = 0.05, coulomb_friction_n_m_max = 0.2;
  double viscous_friction_n_m_s_min = 0.01, viscous_friction_n_m_s_max = 0.05;
  double rotor_inertia_spread = 0.35;
  double gearbox_efficiency_min = 0.6, gearbox_efficiency_max = 0.8;
  double supply_ratio_min = 0.9, supply_ratio_max = 1.2;
  double calibration_offset_max_deg = 1.0;
  // The inertial unit (sensors.h; docs/concepts/sensors.md): its delay uniform on [min, max],
  // each axis's bias U(-max, max).
  double imu_delay_s_min = 0.01, imu_delay_s_max = 0.03;
  double gyro_bias_max_rad_per_s = 0.02;
  double accel_bias_max_mps2 = 0.1;
};

// One condition's draw of the nao-dc servo's parameters.
struct ActuatorDraw {
  double transport_delay_s = 0.0;
  double backlash_deg = 0.0;
  double coulomb_friction_n_m = 0.0;
  double viscous_friction_n_m_s = 0.0;
  double rotor_inertia_scale = 1.0;
  double gearbox_efficiency = 0.7;
  double supply_ratio = 1.0;
  std::vector<double> calibration_offsets_deg;  // per leg joint, gait order
  double imu_delay_s = 0.01;
  std::vector<double> gyro_bias_rad_per_s;  // x, y, z
  std::vector<double> accel_bias_mps2;      // x, y, z
};

// The distribution conditions are drawn from. Each condition draws every item independently.
struct ConditionRanges {
  std::vector<double> time_steps_s = {0.002, 0.001};  // one of these, uniformly
  std::vector<int> solver_iterations = {10, 20};      // one of these, uniformly
  double foot_friction_min = 0.5, foot_friction_max = 1.0;  // uniform (docs/concepts/engines.md, "Friction")
  double mass_spread = 0.10;        // each body's mass and inertia x U(1 - s, 1 + s)
  double servo_gain_spread = 0.30;  // the servo gain x U(1 - s, 1 + s)
  double push_max_n_s = 1.0;        // horizontal torso impulse U(0, max), any direction, at a uniform gait time in [2 s, duration - 1 s]
  double slope_max_deg = 2.0;       // ground slope U(-max, max) along the walking direction
  // The engine of each condition, in turn: condition i runs in engines[i mod size]; empty (the
  // default): the trial's own engine. With both engines a gait must survive Bullet and MuJoCo
  // alike (docs/concepts/engines.md). Not drawn, so the other items' streams do not depend on it.
  std::vector<EngineKind> engines;
  ActuatorRanges actuator;  // the nao-dc servo's items (drawn for trials on it only)
};

struct Condition {
  std::optional<EngineKind> engine;  // unset: the trial's own engine
  double time_step_s = 0.002;
  int solver_iterations = 10;
  double foot_friction = 0.8;
  double servo_gain_scale = 1.0;
  std::vector<double> body_mass_scale;
  double push_impulse_n_s = 0.0, push_direction_rad = 0.0, push_time_s = 0.0;
  double slope_deg = 0.0;
  std::optional<ActuatorDraw> actuator;  // the nao-dc servo's draw; unset for the other servos
};

// Independent random streams: conditions used while evolving and conditions used to validate
// never come from the same seeds (a validation never reuses a condition the search saw).
enum class ConditionStream : std::uint64_t { kEvolution = 0x45564f4c5645ULL, kValidation = 0x56414c4944ULL };
std::uint64_t ConditionSeed(std::uint64_t seed, ConditionStream stream, int index);

// n conditions for a model with `bodies` simulated bodies and gait time duration_s; with
// `actuator` (a trial on the nao-dc servo) each also draws the servo's parameters.
std::vector<Condition> SampleConditions(const ConditionRanges& ranges, int n, std::uint64_t seed,
                                        ConditionStream stream, int bodies, double duration_s,
                                        bool actuator = false);
// What each condition draws for a trial with these options: "time_step_s", ..., and the
// nao-dc servo's items when the trial runs on it (validate prints them).
std::vector<std::string> DrawnItems(const TrialOptions& base, const ConditionRanges& ranges);
void Validate(const ConditionRanges& r, std::string_view path);
// Throws Error(kInvalidArgument) naming `path` when a condition drawn from `r` would not be a
// valid trial on `base` (Apply, then Validate): a time step longer than base's control period,
// a servo gain spread that takes base's gain out of its range, MuJoCo among the engines with
// the constraint servo. Every time step and engine is checked at both ends of the other ranges.
void ValidateConditions(const TrialOptions& base, const ConditionRanges& r, std::string_view path);
// Ranges from a JSON object with the keys of an experiment's `robust.ranges`; a key left out
// keeps its default. Throws InvalidArgument naming the path of the first bad value.
ConditionRanges ConditionRangesFromJson(const nlohmann::json& j, std::string_view path);

// The trial options of one condition: `base` with the condition's physics, servo and
// perturbations (and no robust section).
TrialOptions Apply(const TrialOptions& base, const Condition& c);
// The settings written in trial options JSON `trial` that Apply replaces with each condition's
// own value, by their paths under "trial" (e.g. "physics.time_step_s"; "engine" when the ranges
// name engines): what such a setting still decides is the nominal trial alone.
std::vector<std::string> SettingsConditionsReplace(const nlohmann::json& trial,
                                                   const ConditionRanges& r);
nlohmann::json ToJson(const Condition& c);

// How the fitness of the conditions becomes one number.
enum class Aggregate { kWorst, kMeanMinusKStd };
double AggregateFitness(const std::vector<double>& fitness, Aggregate how, double k);

struct RobustOptions {
  int conditions = 0;  // 0: one nominal trial (no robust evaluation)
  Aggregate aggregate = Aggregate::kWorst;
  double k = 1.0;      // for kMeanMinusKStd
  ConditionRanges ranges;
};
RobustOptions RobustOptionsFromJson(const nlohmann::json& j, std::string_view path);
nlohmann::json ToJson(const RobustOptions& r);

inline constexpr fields::Choices<Aggregate, 2> kAggregates{{{Aggregate::kWorst, "worst"},
                                                            {Aggregate::kMeanMinusKStd, "mean_minus_k_std"}}};

// The fields, each declared once (fields.h).
template <class V>
void Fields(V& v, ActuatorRanges& r) {
  using fields::Between;
  v.Number("transport_delay_s_min", r.transport_delay_s_min, Between(0, 0.2), "Transport delay, uniform on [min, max].");
  v.Number("transport_delay_s_max", r.transport_delay_s_max, Between(0, 0.2), "Transport delay, uniform on [min, max].");
  v.Number("backlash_deg_min", r.backlash_deg_min, Between(0, 10), "The gears' play, uniform on [min, max].");
  v.Number("backlash_deg_max", r.backlash_deg_max, Between(0, 10), "The gears' play, uniform on [min, max].");
  v.Number("coulomb_friction_n_m_min", r.coulomb_friction_n_m_min, Between(0, 2), "Coulomb friction, uniform on [min, max].");
  v.Number("coulomb_friction_n_m_max", r.coulomb_friction_n_m_max, Between(0, 2), "Coulomb friction, uniform on [min, max].");
  v.Number("viscous_friction_n_m_s_min", r.viscous_friction_n_m_s_min, Between(0, 1), "Viscous friction, uniform on [min, max].");
  v.Number("viscous_friction_n_m_s_max", r.viscous_friction_n_m_s_max, Between(0, 1), "Viscous friction, uniform on [min, max].");
  v.Number("rotor_inertia_spread", r.rotor_inertia_spread, Between(0, 0.9), "Every motor's rotor inertia times U(1 - s, 1 + s).");
  v.Number("gearbox_efficiency_min", r.gearbox_efficiency_min, Between(0.05, 1), "Gearbox efficiency, uniform on [min, max].");
  v.Number("gearbox_efficiency_max", r.gearbox_efficiency_max, Between(0.05, 1), "Gearbox efficiency, uniform on [min, max].");
  v.Number("supply_ratio_min", r.supply_ratio_min, Between(0.5, 1.5), "Supply voltage over nominal, uniform on [min, max].");
  v.Number("supply_ratio_max", r.supply_ratio_max, Between(0.5, 1.5), "Supply voltage over nominal, uniform on [min, max].");
  v.Number("calibration_offset_max_deg", r.calibration_offset_max_deg, Between(0, 10),
           "Each leg joint's encoder offset U(-max, max).");
  v.Number("imu_delay_s_min", r.imu_delay_s_min, Between(0, 0.2), "The inertial unit's delay, uniform on [min, max].");
  v.Number("imu_delay_s_max", r.imu_delay_s_max, Between(0, 0.2), "The inertial unit's delay, uniform on [min, max].");
  v.Number("gyro_bias_max_rad_per_s", r.gyro_bias_max_rad_per_s, Between(0, 1), "Each gyrometer axis's bias U(-max, max).");
  v.Number("accel_bias_max_mps2", r.accel_bias_max_mps2, Between(0, 5), "Each accelerometer axis's bias U(-max, max).");
}

template <class V>
void Fields(V& v, ActuatorDraw& d) {
  using fields::Between;
  v.Number("transport_delay_s", d.transport_delay_s, Between(0, 0.2), "The transport delay drawn.");
  v.Number("backlash_deg", d.backlash_deg, Between(0, 10), "The gears' play drawn.");
  v.Number("coulomb_friction_n_m", d.coulomb_friction_n_m, Between(0, 2), "The Coulomb friction drawn.");
  v.Number("viscous_friction_n_m_s", d.viscous_friction_n_m_s, Between(0, 1), "The viscous friction drawn.");
  v.Number("rotor_inertia_scale", d.rotor_inertia_scale, Between(0, 10), "The rotor inertias' scale drawn.");
  v.Number("gearbox_efficiency", d.gearbox_efficiency, Between(0.05, 1), "The gearbox efficiency drawn.");
  v.Number("supply_ratio", d.supply_ratio, Between(0.5, 1.5), "The supply ratio drawn.");
  v.NumberList("calibration_offsets_deg", d.calibration_offsets_deg, fields::List{Between(-10, 10)},
               "Each leg joint's encoder offset drawn, in the gait's joint order.");
  v.Number("imu_delay_s", d.imu_delay_s, Between(0, 0.2), "The inertial unit's delay drawn.");
  v.NumberList("gyro_bias_rad_per_s", d.gyro_bias_rad_per_s, fields::List{Between(-1, 1)}, "The gyrometer's bias drawn (x, y, z).");
  v.NumberList("accel_bias_mps2", d.accel_bias_mps2, fields::List{Between(-5, 5)}, "The accelerometer's bias drawn (x, y, z).");
}

template <class V>
void Fields(V& v, ConditionRanges& r) {
  using fields::Between;
  v.NumberList("time_steps_s", r.time_steps_s, fields::List{Between(1e-5, 0.01), 1}, "Physics steps, one drawn uniformly per condition.");
  v.IntegerList("solver_iterations", r.solver_iterations, fields::List{Between(1, 1000), 1},
                "Solver iterations, one drawn uniformly per condition.");
  v.Number("foot_friction_min", r.foot_friction_min, Between(0, 10), "Foot friction, drawn uniformly from [min, max].");
  v.Number("foot_friction_max", r.foot_friction_max, Between(0, 10), "Foot friction, drawn uniformly from [min, max].");
  v.Number("mass_spread", r.mass_spread, Between(0, 0.5), "Each body's mass and inertia times U(1 - s, 1 + s).");
  v.Number("servo_gain_spread", r.servo_gain_spread, Between(0, 0.9), "The servo gain times U(1 - s, 1 + s).");
  v.Number("push_max_n_s", r.push_max_n_s, Between(0, 20),
           "A horizontal torso impulse U(0, max), any direction, at a uniform gait time in [2 s, duration - 1 s].");
  v.Number("slope_max_deg", r.slope_max_deg, Between(0, 15), "Ground slope U(-max, max) along the walking direction.");
  v.EnumList("engines", r.engines, kEngines, "Condition i runs in engines[i mod size]; empty: the trial's own engine.");
  v.Object("actuator", r.actuator, "The nao-dc servo's items, drawn for trials on that servo only.");
}

template <class V>
void Fields(V& v, RobustOptions& r) {
  v.Integer("conditions", r.conditions, fields::Between(0, 100), "Conditions each genome is tried under (0: one nominal trial).");
  v.Enum("aggregate", r.aggregate, kAggregates, "How the conditions' fitness becomes one: the worst, or mean - k std.");
  v.Number("k", r.k, fields::Between(0, 10), "The k of mean_minus_k_std.");
  v.Object("ranges", r.ranges, "The distribution the conditions are drawn from.");
}

// The q-quantile (0..1) of values by linear interpolation; 0 for an empty set.
double Quantile(std::vector<double> values, double q);

}  // namespace evogait::sim
