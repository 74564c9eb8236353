#include "evogait/sim/conditions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "evogait/common/error.h"
#include "evogait/common/hash.h"
#include "evogait/common/fields_json.h"
#include "evogait/sim/fitness.h"
#include "evogait/sim/trial_json.h"
#include "evogait/gait/cpg.h"

namespace evogait::sim {
namespace {

// Portable uniform in [0, 1) from the raw 64-bit output.
double U01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double Uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * U01(rng); }

}  // namespace

std::uint64_t ConditionSeed(std::uint64_t seed, ConditionStream stream, int index) {
  return SplitMix64(SplitMix64(seed ^ static_cast<std::uint64_t>(stream)) + static_cast<std::uint64_t>(index));
}

std::vector<Condition> SampleConditions(const ConditionRanges& r, int n, std::uint64_t seed, ConditionStream stream,
                                        int bodies, double duration_s, bool actuator) {
  std::vector<Condition> out;
  for (int i = 0; i < n; ++i) {
    std::mt19937_64 rng(ConditionSeed(seed, stream, i));
    Condition c;
    c.time_step_s = r.time_steps_s[static_cast<std::size_t>(U01(rng) * static_cast<double>(r.time_steps_s.size()))];
    c.solver_iterations =
        r.solver_iterations[static_cast<std::size_t>(U01(rng) * static_cast<double>(r.solver_iterations.size()))];
    c.foot_friction = Uniform(rng, r.foot_friction_min, r.foot_friction_max);
    c.servo_gain_scale = Uniform(rng, 1.0 - r.servo_gain_spread, 1.0 + r.servo_gain_spread);
    for (int b = 0; b < bodies; ++b) c.body_mass_scale.push_back(Uniform(rng, 1.0 - r.mass_spread, 1.0 + r.mass_spread));
    c.push_impulse_n_s = Uniform(rng, 0.0, r.push_max_n_s);
    c.push_direction_rad = Uniform(rng, -std::numbers::pi, std::numbers::pi);
    c.push_time_s = Uniform(rng, std::min(2.0, duration_s), std::max(std::min(2.0, duration_s), duration_s - 1.0));
    c.slope_deg = Uniform(rng, -r.slope_max_deg, r.slope_max_deg);
    if (!r.engines.empty()) c.engine = r.engines[static_cast<std::size_t>(i) % r.engines.size()];
    if (actuator) {  // a stream of its own: the draws above are the same without it
      std::mt19937_64 arng(SplitMix64(ConditionSeed(seed, stream, i) ^ 0x4e414f2d4443ULL));
      const ActuatorRanges& a = r.actuator;
      ActuatorDraw d;
      d.transport_delay_s = Uniform(arng, a.transport_delay_s_min, a.transport_delay_s_max);
      d.backlash_deg = Uniform(arng, a.backlash_deg_min, a.backlash_deg_max);
      d.coulomb_friction_n_m = Uniform(arng, a.coulomb_friction_n_m_min, a.coulomb_friction_n_m_max);
      d.viscous_friction_n_m_s = Uniform(arng, a.viscous_friction_n_m_s_min, a.viscous_friction_n_m_s_max);
      d.rotor_inertia_scale = Uniform(arng, 1.0 - a.rotor_inertia_spread, 1.0 + a.rotor_inertia_spread);
      d.gearbox_efficiency = Uniform(arng, a.gearbox_efficiency_min, a.gearbox_efficiency_max);
      d.supply_ratio = Uniform(arng, a.supply_ratio_min, a.supply_ratio_max);
      for (std::size_t j = 0; j < gait::kLegJointCount; ++j)
        d.calibration_offsets_deg.push_back(Uniform(arng, -a.calibration_offset_max_deg, a.calibration_offset_max_deg));
      d.imu_delay_s = Uniform(arng, a.imu_delay_s_min, a.imu_delay_s_max);  // after the servo's: those are unchanged
      for (int k = 0; k < 3; ++k) d.gyro_bias_rad_per_s.push_back(Uniform(arng, -a.gyro_bias_max_rad_per_s, a.gyro_bias_max_rad_per_s));
      for (int k = 0; k < 3; ++k) d.accel_bias_mps2.push_back(Uniform(arng, -a.accel_bias_max_mps2, a.accel_bias_max_mps2));
      c.actuator = d;
    }
    out.push_back(c);
  }
  return out;
}

void Validate(const ConditionRanges& r, std::string_view path) {
  fields::Check(r, path);
  if (!(r.foot_friction_min <= r.foot_friction_max))
    ThrowInvalid(JoinPath(path, "foot_friction_min") + ": need 0 <= min <= max <= 10");
  const ActuatorRanges& a = r.actuator;
  const std::pair<const char*, std::pair<double, double>> pairs[] = {
      {"transport_delay_s_min", {a.transport_delay_s_min, a.transport_delay_s_max}},
      {"backlash_deg_min", {a.backlash_deg_min, a.backlash_deg_max}},
      {"coulomb_friction_n_m_min", {a.coulomb_friction_n_m_min, a.coulomb_friction_n_m_max}},
      {"viscous_friction_n_m_s_min", {a.viscous_friction_n_m_s_min, a.viscous_friction_n_m_s_max}},
      {"gearbox_efficiency_min", {a.gearbox_efficiency_min, a.gearbox_efficiency_max}},
      {"supply_ratio_min", {a.supply_ratio_min, a.supply_ratio_max}},
      {"imu_delay_s_min", {a.imu_delay_s_min, a.imu_delay_s_max}}};
  for (const auto& [key, range] : pairs)
    if (!(range.first <= range.second))
      ThrowInvalid(JoinPath(JoinPath(path, "actuator"), key) + ": must not exceed the max");
}

void ValidateConditions(const TrialOptions& base, const ConditionRanges& r, std::string_view path) {
  Validate(r, path);
  std::vector<std::optional<EngineKind>> engines;
  if (r.engines.empty()) engines.push_back(std::nullopt);
  for (EngineKind e : {EngineKind::kBullet, EngineKind::kMujoco})
    if (std::find(r.engines.begin(), r.engines.end(), e) != r.engines.end()) engines.push_back(e);
  const double d = base.duration_s;
  for (double step : r.time_steps_s)
    for (const auto& engine : engines)
      for (double side : {-1.0, 1.0}) {
        Condition c;
        c.engine = engine;
        c.time_step_s = step;
        c.solver_iterations = r.solver_iterations.front();
        c.foot_friction = side < 0 ? r.foot_friction_min : r.foot_friction_max;
        c.servo_gain_scale = 1.0 + side * r.servo_gain_spread;
        c.body_mass_scale = {1.0 + side * r.mass_spread};
        c.push_impulse_n_s = side < 0 ? 0.0 : r.push_max_n_s;
        c.push_direction_rad = side * std::numbers::pi;
        c.push_time_s = side < 0 ? std::min(2.0, d) : std::max(std::min(2.0, d), d - 1.0);
        c.slope_deg = side * r.slope_max_deg;
        try {
          Validate(Apply(base, c));
        } catch (const Error& e) {
          throw Error(e.code(), std::string(path) + ": a condition at a time step of " + FormatNumber(step) + " s" +
                                    (engine ? " in " + std::string(ToString(*engine)) : std::string()) +
                                    " is not a valid trial: " + e.what());
        }
      }
}

TrialOptions Apply(const TrialOptions& base, const Condition& c) {
  TrialOptions o = base;
  if (c.engine) o.engine = *c.engine;
  o.physics.time_step_s = c.time_step_s;
  o.physics.solver_iterations = c.solver_iterations;
  o.physics.foot_friction = c.foot_friction;
  o.physics.body_mass_scale = c.body_mass_scale;
  o.physics.push_impulse_n_s = c.push_impulse_n_s;
  o.physics.push_direction_rad = c.push_direction_rad;
  o.physics.push_time_s = c.push_time_s;
  o.physics.slope_deg = c.slope_deg;
  o.servo.position_gain_per_s = base.servo.position_gain_per_s * c.servo_gain_scale;
  o.servo.board_gain_per_rad = base.servo.board_gain_per_rad * c.servo_gain_scale;  // nao-dc's gain
  if (c.actuator && base.servo.model == ServoModel::kNaoDc) {
    const ActuatorDraw& d = *c.actuator;
    o.servo.transport_delay_s = d.transport_delay_s;
    o.servo.backlash_deg = d.backlash_deg;
    o.servo.coulomb_friction_n_m = d.coulomb_friction_n_m;
    o.servo.viscous_friction_n_m_s = d.viscous_friction_n_m_s;
    o.servo.rotor_inertia_scale = base.servo.rotor_inertia_scale * d.rotor_inertia_scale;
    o.servo.gearbox_efficiency = d.gearbox_efficiency;
    o.servo.supply_ratio = d.supply_ratio;
    o.servo.calibration_offsets_deg = d.calibration_offsets_deg;
    o.sensors.imu_delay_s = d.imu_delay_s;
    o.sensors.gyro_bias_rad_per_s = d.gyro_bias_rad_per_s;
    o.sensors.accel_bias_mps2 = d.accel_bias_mps2;
  }
  // The control period must stay a whole number of steps (10 ms at 1 or 2 ms).
  return o;
}

nlohmann::json ToJson(const Condition& c) {
  nlohmann::json j = {{"time_step_s", c.time_step_s},
          {"solver_iterations", c.solver_iterations},
          {"foot_friction", c.foot_friction},   {"servo_gain_scale", c.servo_gain_scale},
          {"body_mass_scale", c.body_mass_scale}, {"push_impulse_n_s", c.push_impulse_n_s},
          {"push_direction_rad", c.push_direction_rad}, {"push_time_s", c.push_time_s},
          {"slope_deg", c.slope_deg}};
  if (c.engine) j["engine"] = ToString(*c.engine);
  if (c.actuator) j["actuator"] = fields::Write(*c.actuator);
  return j;
}

std::vector<std::string> DrawnItems(const TrialOptions& base, const ConditionRanges& r) {
  std::vector<std::string> items = {"time_step_s", "solver_iterations", "foot_friction", "servo_gain_scale",
                                    "body_mass_scale", "push", "slope_deg"};
  if (!r.engines.empty()) items.emplace_back("engine (in turn)");
  if (base.servo.model == ServoModel::kNaoDc)
    for (const char* k : {"transport_delay_s", "backlash_deg", "coulomb_friction_n_m", "viscous_friction_n_m_s",
                          "rotor_inertia_scale", "gearbox_efficiency", "supply_ratio", "calibration_offsets_deg",
                          "imu_delay_s", "gyro_bias_rad_per_s", "accel_bias_mps2"})
      items.emplace_back(k);
  return items;
}

double AggregateFitness(const std::vector<double>& f, Aggregate how, double k) {
  if (f.empty()) return 0.0;
  if (how == Aggregate::kWorst) return *std::min_element(f.begin(), f.end());
  double mean = 0.0;
  for (double x : f) mean += x;
  mean /= static_cast<double>(f.size());
  double var = 0.0;
  for (double x : f) var += (x - mean) * (x - mean);
  var /= static_cast<double>(f.size());
  return std::max(0.0, mean - k * std::sqrt(var));
}

ConditionRanges ConditionRangesFromJson(const nlohmann::json& j, std::string_view path) {
  ConditionRanges r;
  fields::Read(j, path, r);
  Validate(r, path);
  return r;
}

std::vector<std::string> SettingsConditionsReplace(const nlohmann::json& trial,
                                                   const ConditionRanges& r) {
  std::vector<std::string> out;
  if (!trial.is_object()) return out;
  if (!r.engines.empty() && trial.contains("engine")) out.push_back("engine");
  if (!trial.contains("physics") || !trial["physics"].is_object()) return out;
  for (const char* key : {"time_step_s", "solver_iterations", "foot_friction", "body_mass_scale",
                          "push_impulse_n_s", "push_direction_rad", "push_time_s", "slope_deg"})
    if (trial["physics"].contains(key)) out.push_back(std::string("physics.").append(key));
  return out;
}

RobustOptions RobustOptionsFromJson(const nlohmann::json& j, std::string_view path) {
  RobustOptions r;
  fields::Read(j, path, r);
  Validate(r.ranges, JoinPath(path, "ranges"));
  return r;
}

nlohmann::json ToJson(const RobustOptions& r) { return fields::Write(r); }

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

}  // namespace evogait::sim
