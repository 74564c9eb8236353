// Configuration of the physics, the servos and a trial: plain structs with defaults, one
// validation function each, a strict JSON form. Every default is chosen and explained in
// docs/simulator.md.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>
#include <string_view>

namespace evogait::sim {

struct PhysicsOptions {
  double time_step_s = 0.002;       // fixed physics step
  int solver_iterations = 10;       // sequential-impulse iterations per step
  double foot_friction = 0.8;       // Coulomb coefficient sole-ground
  double body_friction = 0.5;       // other robot parts against the ground
  double gravity_mps2 = 9.81;
  // Perturbations used by robustness conditions (conditions.h); the defaults are none.
  double slope_deg = 0.0;              // ground inclined about y: > 0 uphill along +x
  std::vector<double> body_mass_scale;  // per simulated body (empty: all 1)
  double push_impulse_n_s = 0.0;       // horizontal impulse on the torso...
  double push_direction_rad = 0.0;     // ...in this world direction (0 = +x)...
  double push_time_s = 0.0;            // ...applied over one control tick at this gait time
  // Honest-physics switches, on by default; off reproduces the physics before they existed.
  bool hard_stops = true;      // joints stop at their URDF limits under any load
  bool leg_collisions = true;  // feet, shins and thighs of one leg collide with the other's
};

// How an engine realises the servo law in each physics step (servo.h).
enum class ServoMode {
  // The torque that brings the joint to the commanded speed within the step for its own
  // inertia (its subtree about the axis plus the armature), clipped to the motor's range, applied
  // as an explicit joint torque. Both engines; the default.
  kExplicit,
  // Bullet only: a velocity constraint row per joint, solved together with the contacts, its
  // impulse bounded by the motor's torque * step (the physics before the explicit servo, with
  // armature_kg_m2 = 0). The MuJoCo engine refuses it.
  kConstraint,
};
std::string_view ToString(ServoMode m);
ServoMode ServoModeFromString(std::string_view s, std::string_view path);

// Joint servos like the Nao's: a position target held between control ticks, and inside every
// physics step a velocity command gain * (target - angle), capped at the joint's velocity limit,
// realised by a motor whose torque is limited by its DC motor's torque-speed line and by the
// joint's continuous (effort) limit (servo.h; the figures and their sources in docs/simulator.md).
struct ServoOptions {
  double control_rate_hz = 100.0;   // how often targets are updated (the Nao's DCM runs 100 Hz)
  double position_gain_per_s = 50.0;
  double effort_scale = 1.0;        // multiplies every joint's torque limits
  bool torque_speed_limit = true;   // false: the full effort limit at any speed (the old model)
  double gearbox_efficiency = 0.7;  // share of the motor's stall torque that reaches the joint
  ServoMode mode = ServoMode::kExplicit;
  // Rotor inertia reflected through the gearbox on every actuated joint (kg·m²), in both
  // engines (docs/simulator.md "Servos").
  double armature_kg_m2 = 0.02;
  // The explicit servo's response: the time over which its torque would bring the joint to the
  // commanded speed, at least one physics step. The default, 2 ms (the default step), makes the
  // servo the same law at every step up to 2 ms: the same trial at 0.5 ms then differs from
  // 2 ms by 0.2-0.6 % on the committed gaits that walk, instead of 0.9-2.9 % with one step
  // (docs/simulator.md). 0: one step, whatever the step, so the servo gets stiffer as the step
  // shrinks (the law before). The constraint servo has no response time: its rows reach the
  // command within the step, and it ignores this field.
  double velocity_response_s = 0.002;
};

enum class FitnessPreset {
  kPaper,     // speed combined with lineality and stability by weights; fallen -> 0
  kOriginal,  // the original authors' formula: sqrt(d^3/t) * sqrt(1/deviation) * directionality
  kUpright,   // "paper", plus credit for time upright so that falling later scores more
};

struct FitnessOptions {
  FitnessPreset preset = FitnessPreset::kPaper;
  // kPaper: fitness = w_speed * max(speed, 0) / (1 + w_lineality * lateral + w_stability * accumulated)
  double speed_weight = 1.0;           // per m/s
  double lineality_weight = 2.0;       // per m of final lateral deviation
  double stability_weight = 2.0;       // per m of mean lateral deviation
  double upright_credit = 0.01;        // kUpright: added x (time upright / duration)
  double slip_weight = 0.0;            // divides by (1 + slip_weight * foot slip / speed)
};

// The physics engine a trial runs on: Bullet (the project's simulator) or MuJoCo (the second
// engine that judges gaits; docs/crosscheck.md). Same robot, servo law, trial and indicators.
enum class EngineKind { kBullet, kMujoco };
std::string_view ToString(EngineKind e);
EngineKind EngineKindFromString(std::string_view s, std::string_view path);
// Throws kInvalidArgument if the engine cannot realise the servo's mode (MuJoCo has no
// constraint servo). Validate calls it; so does the MuJoCo engine, for robust conditions that
// switch a trial's engine after its options were validated.
void RequireServoForEngine(EngineKind engine, const ServoOptions& servo);

struct TrialOptions {
  EngineKind engine = EngineKind::kBullet;
  double duration_s = 10.0;           // gait time, after the settle phase
  double settle_s = 1.0;              // standing in the neutral posture before the gait starts
  double blend_s = 1.0;               // gait time over which targets blend from neutral to the gait
  double fall_torso_height_m = 0.20;  // fallen when the torso frame drops below this height...
  double fall_tilt_deg = 50.0;        // ...or the torso's z axis tilts further than this from vertical
  double record_rate_hz = 50.0;       // trajectory sample rate when recording
  double start_noise_deg = 0.0;       // uniform noise on the neutral posture, drawn from `seed`
  std::uint64_t seed = 0;
  PhysicsOptions physics;
  ServoOptions servo;
  FitnessOptions fitness;
};

// Throw Error(kInvalidArgument) naming the first bad field.
void Validate(const TrialOptions& o);

std::string_view ToString(FitnessPreset p);
FitnessPreset FitnessPresetFromString(std::string_view s, std::string_view path);

// Strict JSON: every key optional (defaults above), unknown keys rejected. Nested objects:
// "physics", "servo", "fitness". FromJson validates.
TrialOptions TrialOptionsFromJson(const nlohmann::json& j, std::string_view path = "",
                                  TrialOptions defaults = {});
nlohmann::json ToJson(const TrialOptions& o);
FitnessOptions FitnessOptionsFromJson(const nlohmann::json& j, std::string_view path,
                                      FitnessOptions defaults = {});
nlohmann::json ToJson(const FitnessOptions& o);

}  // namespace evogait::sim
