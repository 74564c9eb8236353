#include "evogait/sim/options.h"

#include <cmath>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"

namespace evogait::sim {
namespace {

void RequireRange(double v, double lo, double hi, const std::string& name) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    ThrowInvalid(name + ": " + FormatNumber(v) + " is outside [" + FormatNumber(lo) + ", " +
                 FormatNumber(hi) + "]");
  }
}

}  // namespace

std::string_view ToString(FitnessPreset p) {
  switch (p) {
    case FitnessPreset::kOriginal:
      return "original";
    case FitnessPreset::kUpright:
      return "upright";
    case FitnessPreset::kPaper:
      break;
  }
  return "paper";
}

FitnessPreset FitnessPresetFromString(std::string_view s, std::string_view path) {
  if (s == "paper") return FitnessPreset::kPaper;
  if (s == "original") return FitnessPreset::kOriginal;
  if (s == "upright") return FitnessPreset::kUpright;
  ThrowInvalid(std::string(path) + ": unknown preset \"" + std::string(s) +
               "\" (expected \"paper\", \"upright\" or \"original\")");
}

std::string_view ToString(EngineKind e) { return e == EngineKind::kMujoco ? "mujoco" : "bullet"; }

EngineKind EngineKindFromString(std::string_view s, std::string_view path) {
  if (s == "bullet") return EngineKind::kBullet;
  if (s == "mujoco") return EngineKind::kMujoco;
  ThrowInvalid(std::string(path) + ": unknown engine \"" + std::string(s) + "\" (expected \"bullet\" or \"mujoco\")");
}

std::string_view ToString(ServoMode m) {
  return m == ServoMode::kConstraint ? "constraint" : "explicit";
}

ServoMode ServoModeFromString(std::string_view s, std::string_view path) {
  if (s == "explicit") return ServoMode::kExplicit;
  if (s == "constraint") return ServoMode::kConstraint;
  ThrowInvalid(std::string(path) + ": unknown servo mode \"" + std::string(s) +
               "\" (expected \"explicit\" or \"constraint\")");
}

void RequireServoForEngine(EngineKind engine, const ServoOptions& servo) {
  if (engine == EngineKind::kMujoco && servo.mode == ServoMode::kConstraint)
    ThrowInvalid(
        "trial.servo.mode: \"constraint\" is Bullet's only; the MuJoCo engine has the explicit "
        "servo");
}

void Validate(const TrialOptions& o) {
  RequireRange(o.duration_s, 0.01, 600.0, "trial.duration_s");
  RequireRange(o.settle_s, 0.0, 10.0, "trial.settle_s");
  RequireRange(o.blend_s, 0.0, 10.0, "trial.blend_s");
  RequireRange(o.fall_torso_height_m, 0.0, 0.35, "trial.fall_torso_height_m");
  RequireRange(o.fall_tilt_deg, 1.0, 180.0, "trial.fall_tilt_deg");
  RequireRange(o.record_rate_hz, 1.0, 1000.0, "trial.record_rate_hz");
  RequireRange(o.start_noise_deg, 0.0, 10.0, "trial.start_noise_deg");
  RequireRange(o.physics.time_step_s, 1e-5, 0.01, "trial.physics.time_step_s");
  if (o.physics.solver_iterations < 1 || o.physics.solver_iterations > 1000)
    ThrowInvalid("trial.physics.solver_iterations: must be in [1, 1000]");
  RequireRange(o.physics.foot_friction, 0.0, 10.0, "trial.physics.foot_friction");
  RequireRange(o.physics.body_friction, 0.0, 10.0, "trial.physics.body_friction");
  RequireRange(o.physics.gravity_mps2, 0.0, 100.0, "trial.physics.gravity_mps2");
  RequireRange(o.physics.slope_deg, -15.0, 15.0, "trial.physics.slope_deg");
  for (double m : o.physics.body_mass_scale) RequireRange(m, 0.5, 2.0, "trial.physics.body_mass_scale[]");
  RequireRange(o.physics.push_impulse_n_s, 0.0, 20.0, "trial.physics.push_impulse_n_s");
  RequireRange(o.physics.push_direction_rad, -7.0, 7.0, "trial.physics.push_direction_rad");
  RequireRange(o.physics.push_time_s, 0.0, 600.0, "trial.physics.push_time_s");
  RequireRange(o.servo.control_rate_hz, 1.0, 1000.0, "trial.servo.control_rate_hz");
  RequireRange(o.servo.position_gain_per_s, 0.1, 10000.0, "trial.servo.position_gain_per_s");
  RequireRange(o.servo.effort_scale, 0.01, 100.0, "trial.servo.effort_scale");
  RequireRange(o.servo.gearbox_efficiency, 0.05, 1.0, "trial.servo.gearbox_efficiency");
  RequireRange(o.servo.armature_kg_m2, 0.0, 1.0, "trial.servo.armature_kg_m2");
  RequireRange(o.servo.velocity_response_s, 0.0, 1.0, "trial.servo.velocity_response_s");
  RequireServoForEngine(o.engine, o.servo);
  if (1.0 / o.servo.control_rate_hz < o.physics.time_step_s * (1.0 - 1e-9))
    ThrowInvalid("trial.servo.control_rate_hz: the control period is shorter than the physics step");
  RequireRange(o.fitness.speed_weight, 0.0, 1e6, "trial.fitness.speed_weight");
  RequireRange(o.fitness.lineality_weight, 0.0, 1e6, "trial.fitness.lineality_weight");
  RequireRange(o.fitness.stability_weight, 0.0, 1e6, "trial.fitness.stability_weight");
  RequireRange(o.fitness.upright_credit, 0.0, 1e6, "trial.fitness.upright_credit");
  RequireRange(o.fitness.slip_weight, 0.0, 1e6, "trial.fitness.slip_weight");
}

FitnessOptions FitnessOptionsFromJson(const nlohmann::json& j, std::string_view path,
                                      FitnessOptions f) {
  RequireObjectWithKeys(j, path,
                        {"preset", "speed_weight", "lineality_weight", "stability_weight",
                         "upright_credit", "slip_weight"});
  std::string preset(ToString(f.preset));
  ReadOptionalString(j, "preset", path, preset);
  f.preset = FitnessPresetFromString(preset, JoinPath(path, "preset"));
  ReadOptionalNumber(j, "speed_weight", path, f.speed_weight);
  ReadOptionalNumber(j, "lineality_weight", path, f.lineality_weight);
  ReadOptionalNumber(j, "stability_weight", path, f.stability_weight);
  ReadOptionalNumber(j, "upright_credit", path, f.upright_credit);
  ReadOptionalNumber(j, "slip_weight", path, f.slip_weight);
  return f;
}

nlohmann::json ToJson(const FitnessOptions& f) {
  return {{"preset", ToString(f.preset)},
          {"speed_weight", f.speed_weight},
          {"lineality_weight", f.lineality_weight},
          {"stability_weight", f.stability_weight},
          {"upright_credit", f.upright_credit},
          {"slip_weight", f.slip_weight}};
}

TrialOptions TrialOptionsFromJson(const nlohmann::json& j, std::string_view path,
                                  TrialOptions o) {
  RequireObjectWithKeys(j, path,
                        {"duration_s", "settle_s", "blend_s", "fall_torso_height_m",
                         "fall_tilt_deg", "record_rate_hz", "start_noise_deg", "seed", "physics",
                         "servo", "fitness", "engine"});
  if (j.contains("engine")) {
    std::string engine;
    ReadOptionalString(j, "engine", path, engine);
    o.engine = EngineKindFromString(engine, JoinPath(path, "engine"));
  }
  ReadOptionalNumber(j, "duration_s", path, o.duration_s);
  ReadOptionalNumber(j, "settle_s", path, o.settle_s);
  ReadOptionalNumber(j, "blend_s", path, o.blend_s);
  ReadOptionalNumber(j, "fall_torso_height_m", path, o.fall_torso_height_m);
  ReadOptionalNumber(j, "fall_tilt_deg", path, o.fall_tilt_deg);
  ReadOptionalNumber(j, "record_rate_hz", path, o.record_rate_hz);
  ReadOptionalNumber(j, "start_noise_deg", path, o.start_noise_deg);
  if (j.contains("seed") && j["seed"].is_number_unsigned()) {
    o.seed = j["seed"].get<std::uint64_t>();  // the full 64-bit range
  } else {
    long long seed = 0;
    ReadOptionalInt(j, "seed", path, seed);
    if (seed < 0) ThrowInvalid(JoinPath(path, "seed") + ": must be >= 0");
    if (j.contains("seed")) o.seed = static_cast<std::uint64_t>(seed);
  }
  if (j.contains("physics")) {
    const std::string p = JoinPath(path, "physics");
    const auto& pj = j["physics"];
    RequireObjectWithKeys(pj, p,
                          {"time_step_s", "solver_iterations", "foot_friction", "body_friction",
                           "gravity_mps2", "slope_deg", "body_mass_scale", "push_impulse_n_s",
                           "push_direction_rad", "push_time_s", "hard_stops", "leg_collisions"});
    ReadOptionalNumber(pj, "time_step_s", p, o.physics.time_step_s);
    long long it = o.physics.solver_iterations;
    ReadOptionalInt(pj, "solver_iterations", p, it);
    if (it < 1 || it > 1000) ThrowInvalid(JoinPath(p, "solver_iterations") + ": must be in [1, 1000]");
    o.physics.solver_iterations = static_cast<int>(it);
    ReadOptionalNumber(pj, "foot_friction", p, o.physics.foot_friction);
    ReadOptionalNumber(pj, "body_friction", p, o.physics.body_friction);
    ReadOptionalNumber(pj, "gravity_mps2", p, o.physics.gravity_mps2);
    ReadOptionalNumber(pj, "slope_deg", p, o.physics.slope_deg);
    ReadOptionalNumber(pj, "push_impulse_n_s", p, o.physics.push_impulse_n_s);
    ReadOptionalNumber(pj, "push_direction_rad", p, o.physics.push_direction_rad);
    ReadOptionalNumber(pj, "push_time_s", p, o.physics.push_time_s);
    ReadOptionalNumberArray(pj, "body_mass_scale", p, o.physics.body_mass_scale);
    ReadOptionalBool(pj, "hard_stops", p, o.physics.hard_stops);
    ReadOptionalBool(pj, "leg_collisions", p, o.physics.leg_collisions);
  }
  if (j.contains("servo")) {
    const std::string p = JoinPath(path, "servo");
    const auto& sj = j["servo"];
    RequireObjectWithKeys(
        sj, p,
        {"control_rate_hz", "position_gain_per_s", "effort_scale", "torque_speed_limit",
         "gearbox_efficiency", "mode", "armature_kg_m2", "velocity_response_s"});
    ReadOptionalNumber(sj, "control_rate_hz", p, o.servo.control_rate_hz);
    ReadOptionalNumber(sj, "position_gain_per_s", p, o.servo.position_gain_per_s);
    ReadOptionalNumber(sj, "effort_scale", p, o.servo.effort_scale);
    ReadOptionalBool(sj, "torque_speed_limit", p, o.servo.torque_speed_limit);
    ReadOptionalNumber(sj, "gearbox_efficiency", p, o.servo.gearbox_efficiency);
    if (sj.contains("mode")) {
      std::string mode;
      ReadOptionalString(sj, "mode", p, mode);
      o.servo.mode = ServoModeFromString(mode, JoinPath(p, "mode"));
    }
    ReadOptionalNumber(sj, "armature_kg_m2", p, o.servo.armature_kg_m2);
    ReadOptionalNumber(sj, "velocity_response_s", p, o.servo.velocity_response_s);
    if (sj.contains("velocity_response_s") && o.servo.mode != ServoMode::kExplicit)
      ThrowInvalid(JoinPath(p, "velocity_response_s") +
                   ": only the explicit servo has one (the constraint rows reach the commanded "
                   "speed within the step)");
  }
  if (j.contains("fitness")) {
    o.fitness = FitnessOptionsFromJson(j["fitness"], JoinPath(path, "fitness"), o.fitness);
  }
  Validate(o);
  return o;
}

nlohmann::json ToJson(const TrialOptions& o) {
  nlohmann::json j = {{"duration_s", o.duration_s},
                      {"settle_s", o.settle_s},
                      {"blend_s", o.blend_s},
                      {"fall_torso_height_m", o.fall_torso_height_m},
                      {"fall_tilt_deg", o.fall_tilt_deg},
                      {"record_rate_hz", o.record_rate_hz},
                      {"start_noise_deg", o.start_noise_deg},
                      {"seed", o.seed},
                      {"physics",
                       {{"time_step_s", o.physics.time_step_s},
                        {"solver_iterations", o.physics.solver_iterations},
                        {"foot_friction", o.physics.foot_friction},
                        {"body_friction", o.physics.body_friction},
                        {"gravity_mps2", o.physics.gravity_mps2},
                        {"slope_deg", o.physics.slope_deg},
                        {"body_mass_scale", o.physics.body_mass_scale},
                        {"push_impulse_n_s", o.physics.push_impulse_n_s},
                        {"push_direction_rad", o.physics.push_direction_rad},
                        {"push_time_s", o.physics.push_time_s},
                        {"hard_stops", o.physics.hard_stops},
                        {"leg_collisions", o.physics.leg_collisions}}},
                      {"servo",
                       {{"control_rate_hz", o.servo.control_rate_hz},
                        {"position_gain_per_s", o.servo.position_gain_per_s},
                        {"effort_scale", o.servo.effort_scale},
                        {"torque_speed_limit", o.servo.torque_speed_limit},
                        {"gearbox_efficiency", o.servo.gearbox_efficiency},
                        {"mode", ToString(o.servo.mode)},
                        {"armature_kg_m2", o.servo.armature_kg_m2}}},
                      {"fitness", ToJson(o.fitness)},
                      {"engine", ToString(o.engine)}};
  // Only the explicit servo has a response time; the constraint servo's JSON has none, so that
  // it reads back.
  if (o.servo.mode == ServoMode::kExplicit)
    j["servo"]["velocity_response_s"] = o.servo.velocity_response_s;
  return j;
}

}  // namespace evogait::sim
