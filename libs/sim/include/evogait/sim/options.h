// Configuration of the physics, the servos and a trial: plain structs with defaults, each field
// declared once (Fields below, fields.h), from which come the strict JSON form, the bounds
// checks, the schema and the options reference. Every default is chosen and explained in
// docs/concepts/ (and docs/reference/options.md).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "evogait/common/fields.h"

namespace evogait::sim {

// The physics of the robot's joints and legs, by name: each a combination that was measured and
// that stored experiments and committed figures use (docs/notes/physics-history.md).
enum class PhysicsModel {
  kCurrent,     // joints stop at their URDF limits under any load; one leg collides with the other
  kStopsOnly,   // hard stops, no collisions between the legs (the physics of early 2026)
  kFreeJoints,  // neither (the first physics)
};

struct PhysicsOptions {
  PhysicsModel model = PhysicsModel::kCurrent;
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
};
// What the model says: joints stop at their URDF limits under any load; the feet, shins and
// thighs of one leg collide with the other's.
bool HardStops(const PhysicsOptions& p);
bool LegCollisions(const PhysicsOptions& p);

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

// The servo, by name: the law an engine realises and the motor limits it respects.
enum class ServoModel {
  kIdeal,           // the explicit servo, its torque within the DC motor's torque-speed line
  kConstraint,      // Bullet's motor rows (ServoMode::kConstraint), the same torque-speed line
  kConstraintFlat,  // Bullet's motor rows with the full effort limit at any speed (the first servo)
  // The Nao's own: its motor board's fixed-gain position loop driving a voltage-limited DC motor
  // with back-EMF, through a gearbox with play and friction, reading a quantised encoder with a
  // calibration offset; each motor's rotor inertia (DcJointServo, servo.h).
  kNaoDc,
};
ServoMode ModeOf(ServoModel m);
// Whether the DC motor's torque-speed line limits the torque (else: the effort limit at any speed).
bool TorqueSpeedLimit(ServoModel m);

// Joint servos like the Nao's: a position target held between control ticks, and inside every
// physics step a velocity command gain * (target - angle), capped at the joint's velocity limit,
// realised by a motor whose torque is limited by its DC motor's torque-speed line and by the
// joint's continuous (effort) limit (servo.h; the figures and their sources in docs/concepts/actuators.md).
struct ServoOptions {
  double control_rate_hz = 100.0;   // how often targets are updated (the Nao's DCM runs 100 Hz)
  double position_gain_per_s = 50.0;
  ServoModel model = ServoModel::kIdeal;
  double effort_scale = 1.0;        // multiplies every joint's torque limits
  double gearbox_efficiency = 0.7;  // share of the motor's stall torque that reaches the joint
  // Rotor inertia reflected through the gearbox on every actuated joint (kg·m²), in both
  // engines (docs/concepts/actuators.md "Servos").
  double armature_kg_m2 = 0.02;
  // The explicit servo's response: the time over which its torque would bring the joint to the
  // commanded speed, at least one physics step. The default, 2 ms (the default step), makes the
  // servo the same law at every step up to 2 ms: the same trial at 0.5 ms then differs from
  // 2 ms by 0.2-0.6 % on the committed gaits that walk, instead of 0.9-2.9 % with one step
  // (docs/concepts/actuators.md). 0: one step, whatever the step, so the servo gets stiffer as the step
  // shrinks (the law before). The constraint servo has no response time: its rows reach the
  // command within the step, and it ignores this field.
  double velocity_response_s = 0.002;
  // From a joint command to the servo acting on it (the DCM's cycle plus the motor board's):
  // targets given at t act from the first step at or after t + delay (delayed_engine.h).
  double transport_delay_s = 0.0;
  // The "nao-dc" model's (docs/notes/actuator-sources.md §7 gives each value's source and range).
  double board_gain_per_rad = 8.0;       // PWM duty per radian of measured error (full at 7.2°)
  double stiffness = 1.0;                // the torque cap, a share of the stall torque
  double supply_ratio = 1.0;             // supply voltage / nominal
  double backlash_deg = 1.0;             // the gears' play, joint side, in total
  double coulomb_friction_n_m = 0.10;    // joint side
  double viscous_friction_n_m_s = 0.02;  // joint side, beyond the back-EMF
  int encoder_bits = 12;                 // per turn of the joint; 0: exact
  double rotor_inertia_scale = 1.0;      // times each motor's N² J
  std::vector<double> calibration_offsets_deg;  // per leg joint, gait order; empty: none
};

// What the robot's sensors read (sensors.h; sources and ranges in docs/concepts/sensors.md): the
// inertial unit in the torso, a gyrometer and an accelerometer at their frames, read at the
// control rate with Gaussian noise, a constant bias and a delay; and the foot pressure
// sensors. Only a feedback gait (gait/controller.h) reads the inertial unit, so they change no
// open-loop trial.
struct SensorOptions {
  double imu_delay_s = 0.01;             // from the motion to the reading the controller gets
  double gyro_noise_rad_per_s = 0.005;   // standard deviation per reading, each axis
  double accel_noise_mps2 = 0.05;        // standard deviation per reading, each axis
  std::vector<double> gyro_bias_rad_per_s;  // x, y, z; empty: none
  std::vector<double> accel_bias_mps2;      // x, y, z; empty: none
  double fsr_noise_n = 0.2;                 // each foot pressure sensor, standard deviation per reading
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
// engine that judges gaits; docs/concepts/engines.md). Same robot, servo law, trial and indicators.
enum class EngineKind { kBullet, kMujoco };
std::string_view ToString(EngineKind e);
EngineKind EngineKindFromString(std::string_view s, std::string_view path);
// Throws kInvalidArgument if the engine cannot realise the servo's model (MuJoCo has no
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
  SensorOptions sensors;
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

// The names of the enumerations, in their JSON form.
inline constexpr fields::Choices<ServoModel, 4> kServoModels{{{ServoModel::kIdeal, "ideal"},
                                                              {ServoModel::kConstraint, "constraint"},
                                                              {ServoModel::kConstraintFlat, "constraint-flat"},
                                                              {ServoModel::kNaoDc, "nao-dc"}}};
inline constexpr fields::Choices<PhysicsModel, 3> kPhysicsModels{{{PhysicsModel::kCurrent, "current"},
                                                                  {PhysicsModel::kStopsOnly, "stops-only"},
                                                                  {PhysicsModel::kFreeJoints, "free-joints"}}};

// Options written before the models had names: physics.hard_stops and physics.leg_collisions,
// servo.mode and servo.torque_speed_limit are read as the model they name (physics.model,
// servo.model), so that stored experiments and old option files read as they ran. A
// combination that is no named model is refused (kInvalidArgument), naming the models.
nlohmann::json UpgradeJson(const nlohmann::json& j, std::string_view path, const PhysicsOptions*);
nlohmann::json UpgradeJson(const nlohmann::json& j, std::string_view path, const ServoOptions*);
inline constexpr fields::Choices<FitnessPreset, 3> kFitnessPresets{{{FitnessPreset::kPaper, "paper"},
                                                                     {FitnessPreset::kUpright, "upright"},
                                                                     {FitnessPreset::kOriginal, "original"}}};
inline constexpr fields::Choices<EngineKind, 2> kEngines{{{EngineKind::kBullet, "bullet"}, {EngineKind::kMujoco, "mujoco"}}};

// The fields, each declared once (fields.h).
template <class V>
void Fields(V& v, PhysicsOptions& o) {
  using fields::Between;
  v.Enum("model", o.model, kPhysicsModels,
         "current: joints stop at their URDF limits under any load and one leg collides with the other; stops-only: no "
         "collisions between the legs; free-joints: neither (the physics before them).");
  v.Number("time_step_s", o.time_step_s, Between(1e-5, 0.01), "The fixed physics step.");
  v.Integer("solver_iterations", o.solver_iterations, Between(1, 1000), "Sequential-impulse iterations per step (Bullet).");
  v.Number("foot_friction", o.foot_friction, Between(0, 10), "Coulomb friction coefficient of sole against ground.");
  v.Number("body_friction", o.body_friction, Between(0, 10), "Coulomb friction of the other robot parts against the ground.");
  v.Number("gravity_mps2", o.gravity_mps2, Between(0, 100), "Gravity.");
  v.Number("slope_deg", o.slope_deg, Between(-15, 15), "Ground inclined along the walking direction (gravity tilted); > 0 uphill.");
  v.NumberList("body_mass_scale", o.body_mass_scale, fields::List{Between(0.5, 2.0)},
               "Each body's mass and inertia scale, in the model's body order; empty: all 1.");
  v.Number("push_impulse_n_s", o.push_impulse_n_s, Between(0, 20), "A horizontal impulse on the torso, over one control tick.");
  v.Number("push_direction_rad", o.push_direction_rad, Between(-7, 7), "The push's world direction (0 = +x).");
  v.Number("push_time_s", o.push_time_s, Between(0, 600), "The gait time of the push.");
}

template <class V>
void Fields(V& v, ServoOptions& o) {
  using fields::Between;
  v.Enum("model", o.model, kServoModels,
         "ideal: a joint torque that reaches the commanded speed within the response time, within the DC motor's "
         "torque-speed line; constraint: Bullet's motor rows (Bullet only); constraint-flat: those rows with the full "
         "effort limit at any speed (the first servo); nao-dc: the Nao's motor board, DC motor, gears and encoder.");
  v.Number("control_rate_hz", o.control_rate_hz, Between(1, 1000), "How often the joint targets are updated (the Nao's DCM runs at 100 Hz).");
  v.Number("position_gain_per_s", o.position_gain_per_s, Between(0.1, 10000), "Commanded joint speed per radian of position error.");
  v.Number("effort_scale", o.effort_scale, Between(0.01, 100), "Multiplies every joint's torque limits.");
  v.Number("gearbox_efficiency", o.gearbox_efficiency, Between(0.05, 1), "Share of the motor's stall torque that reaches the joint.");
  if (v.Only(o.model != ServoModel::kNaoDc, "armature_kg_m2", "the servo model is not \"nao-dc\" (its rotor inertia is each motor's)"))
    v.Number("armature_kg_m2", o.armature_kg_m2, Between(0, 1), "Rotor inertia reflected through the gearbox on every actuated joint.");
  if (v.Only(o.model == ServoModel::kIdeal, "velocity_response_s", "the servo model is \"ideal\""))
    v.Number("velocity_response_s", o.velocity_response_s, Between(0, 1),
             "The explicit servo's response time (0: one physics step, whatever the step).");
  v.Number("transport_delay_s", o.transport_delay_s, Between(0, 0.2),
           "From a joint command to the servo acting on it (the Nao's DCM cycle plus its motor board's); 0: none.");
  const bool dc = o.model == ServoModel::kNaoDc;
  const char* when = "the servo model is \"nao-dc\"";
  if (v.Only(dc, "board_gain_per_rad", when))
    v.Number("board_gain_per_rad", o.board_gain_per_rad, Between(0.1, 1000), "nao-dc: the motor board's PWM duty per radian of measured error.");
  if (v.Only(dc, "stiffness", when))
    v.Number("stiffness", o.stiffness, Between(0, 1), "nao-dc: the motor torque's cap, a share of its stall torque (NAOqi's stiffness).");
  if (v.Only(dc, "supply_ratio", when))
    v.Number("supply_ratio", o.supply_ratio, Between(0.5, 1.5), "nao-dc: the supply voltage over the nominal one.");
  if (v.Only(dc, "backlash_deg", when))
    v.Number("backlash_deg", o.backlash_deg, Between(0, 10), "nao-dc: the gears' total play, joint side.");
  if (v.Only(dc, "coulomb_friction_n_m", when))
    v.Number("coulomb_friction_n_m", o.coulomb_friction_n_m, Between(0, 2), "nao-dc: the gears' Coulomb friction, joint side.");
  if (v.Only(dc, "viscous_friction_n_m_s", when))
    v.Number("viscous_friction_n_m_s", o.viscous_friction_n_m_s, Between(0, 1), "nao-dc: viscous friction beyond the back-EMF, joint side.");
  if (v.Only(dc, "encoder_bits", when))
    v.Integer("encoder_bits", o.encoder_bits, Between(0, 24), "nao-dc: the joint encoder's resolution per turn (0: exact).");
  if (v.Only(dc, "rotor_inertia_scale", when))
    v.Number("rotor_inertia_scale", o.rotor_inertia_scale, Between(0, 10), "nao-dc: times each motor's rotor inertia through its gearbox.");
  if (v.Only(dc, "calibration_offsets_deg", when))
    v.NumberList("calibration_offsets_deg", o.calibration_offsets_deg, fields::List{Between(-10, 10)},
                 "nao-dc: each leg joint's encoder offset, in the gait's joint order; empty: none.");
}

template <class V>
void Fields(V& v, SensorOptions& o) {
  using fields::Between;
  v.Number("imu_delay_s", o.imu_delay_s, Between(0, 0.2), "From the torso's motion to the inertial reading the controller gets.");
  v.Number("gyro_noise_rad_per_s", o.gyro_noise_rad_per_s, Between(0, 1), "The gyrometer's noise, standard deviation per reading and axis.");
  v.Number("accel_noise_mps2", o.accel_noise_mps2, Between(0, 10), "The accelerometer's noise, standard deviation per reading and axis.");
  v.NumberList("gyro_bias_rad_per_s", o.gyro_bias_rad_per_s, fields::List{Between(-1, 1)},
               "The gyrometer's bias on x, y, z (three values); empty: none.");
  v.NumberList("accel_bias_mps2", o.accel_bias_mps2, fields::List{Between(-5, 5)},
               "The accelerometer's bias on x, y, z (three values); empty: none.");
  v.Number("fsr_noise_n", o.fsr_noise_n, Between(0, 25), "Each foot pressure sensor's noise, standard deviation per reading.");
}

template <class V>
void Fields(V& v, FitnessOptions& o) {
  using fields::Between;
  v.Enum("preset", o.preset, kFitnessPresets,
         "paper: speed over lineality and stability; upright: paper plus credit for time upright; original: the "
         "original authors' formula.");
  v.Number("speed_weight", o.speed_weight, Between(0, 1e6), "Weight of the speed (per m/s).");
  v.Number("lineality_weight", o.lineality_weight, Between(0, 1e6), "Weight of the final lateral deviation (per m).");
  v.Number("stability_weight", o.stability_weight, Between(0, 1e6), "Weight of the mean lateral deviation (per m).");
  v.Number("upright_credit", o.upright_credit, Between(0, 1e6), "upright: added times the share of the trial spent upright.");
  v.Number("slip_weight", o.slip_weight, Between(0, 1e6), "Divides the fitness by 1 + slip_weight * foot slip / speed.");
}

template <class V>
void Fields(V& v, TrialOptions& o) {
  using fields::Between;
  v.Enum("engine", o.engine, kEngines, "The physics engine of the trial.");
  v.Number("duration_s", o.duration_s, Between(0.01, 600), "Gait time after the settle phase (experiments: at most 60 s).");
  v.Number("settle_s", o.settle_s, Between(0, 10), "Standing in the neutral posture before the gait starts.");
  v.Number("blend_s", o.blend_s, Between(0, 10), "Gait time over which the targets blend from the neutral posture to the gait.");
  v.Number("fall_torso_height_m", o.fall_torso_height_m, Between(0, 0.35), "Fallen when the torso frame drops below this height.");
  v.Number("fall_tilt_deg", o.fall_tilt_deg, Between(1, 180), "Fallen when the torso's z axis tilts further than this from vertical.");
  v.Number("record_rate_hz", o.record_rate_hz, Between(1, 1000), "Trajectory sample rate when recording.");
  v.Number("start_noise_deg", o.start_noise_deg, Between(0, 10), "Uniform noise on the neutral posture's joints, drawn from the seed.");
  v.Unsigned("seed", o.seed, "The trial's random stream (start noise).");
  v.Object("physics", o.physics, "The physics.");
  v.Object("servo", o.servo, "The joint servos.");
  v.Object("sensors", o.sensors, "The inertial unit a feedback gait reads.");
  v.Object("fitness", o.fitness, "How the indicators become one fitness.");
}

}  // namespace evogait::sim
