#include "evogait/sim/options.h"

#include <cmath>

#include "evogait/common/error.h"
#include "evogait/gait/cpg.h"
#include "evogait/common/fields_json.h"
#include "evogait/common/json_fields.h"

namespace evogait::sim {

std::string_view ToString(FitnessPreset p) { return fields::NameOf(kFitnessPresets, p); }
FitnessPreset FitnessPresetFromString(std::string_view s, std::string_view path) {
  return fields::ValueOf(kFitnessPresets, s, path);
}
std::string_view ToString(EngineKind e) { return fields::NameOf(kEngines, e); }
EngineKind EngineKindFromString(std::string_view s, std::string_view path) { return fields::ValueOf(kEngines, s, path); }
bool HardStops(const PhysicsOptions& p) { return p.model != PhysicsModel::kFreeJoints; }
bool LegCollisions(const PhysicsOptions& p) { return p.model == PhysicsModel::kCurrent; }

ServoMode ModeOf(ServoModel m) {
  return m == ServoModel::kConstraint || m == ServoModel::kConstraintFlat ? ServoMode::kConstraint : ServoMode::kExplicit;
}
bool TorqueSpeedLimit(ServoModel m) { return m != ServoModel::kConstraintFlat; }

void RequireServoForEngine(EngineKind engine, const ServoOptions& servo) {
  if (engine == EngineKind::kMujoco && ModeOf(servo.model) == ServoMode::kConstraint)
    ThrowInvalid("trial.servo.model: \"" + std::string(fields::NameOf(kServoModels, servo.model)) +
                 "\" is Bullet's only; the MuJoCo engine has the ideal servo");
}

namespace {

// Takes the boolean `key` out of `j` (absent: `fallback`).
bool TakeBool(nlohmann::json& j, const char* key, std::string_view path, bool fallback) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_boolean()) ThrowInvalid(JoinPath(path, key) + ": expected true or false");
  const bool v = j[key].get<bool>();
  j.erase(key);
  return v;
}

}  // namespace

nlohmann::json UpgradeJson(const nlohmann::json& in, std::string_view path, const PhysicsOptions*) {
  if (!in.is_object() || (!in.contains("hard_stops") && !in.contains("leg_collisions"))) return in;
  if (in.contains("model")) ThrowInvalid(JoinPath(path, "model") + ": give either the model or hard_stops and leg_collisions");
  nlohmann::json j = in;
  const bool stops = TakeBool(j, "hard_stops", path, true);
  const bool collisions = TakeBool(j, "leg_collisions", path, true);
  if (!stops && collisions)
    ThrowInvalid(JoinPath(path, "hard_stops") +
                 ": false with leg_collisions true is no named physics model (physics.model: " +
                 fields::ListNames(kPhysicsModels) + ")");
  j["model"] = fields::NameOf(kPhysicsModels, !stops       ? PhysicsModel::kFreeJoints
                                              : collisions ? PhysicsModel::kCurrent
                                                           : PhysicsModel::kStopsOnly);
  return j;
}

nlohmann::json UpgradeJson(const nlohmann::json& in, std::string_view path, const ServoOptions*) {
  if (!in.is_object() || (!in.contains("mode") && !in.contains("torque_speed_limit"))) return in;
  if (in.contains("model")) ThrowInvalid(JoinPath(path, "model") + ": give either the model or mode and torque_speed_limit");
  nlohmann::json j = in;
  bool constraint = false;
  if (j.contains("mode")) {
    if (!j["mode"].is_string() || (j["mode"] != "explicit" && j["mode"] != "constraint"))
      ThrowInvalid(JoinPath(path, "mode") + ": expected \"explicit\" or \"constraint\"");
    constraint = j["mode"] == "constraint";
    j.erase("mode");
  }
  const bool limit = TakeBool(j, "torque_speed_limit", path, true);
  if (!constraint && !limit)
    ThrowInvalid(JoinPath(path, "torque_speed_limit") +
                 ": false with the explicit servo is no named servo model (servo.model: " +
                 fields::ListNames(kServoModels) + ")");
  j["model"] = fields::NameOf(kServoModels, !constraint ? ServoModel::kIdeal
                                            : limit     ? ServoModel::kConstraint
                                                        : ServoModel::kConstraintFlat);
  return j;
}

void Validate(const TrialOptions& o) {
  fields::Check(o, "trial");
  RequireServoForEngine(o.engine, o.servo);
  if (!o.servo.calibration_offsets_deg.empty() && o.servo.calibration_offsets_deg.size() != gait::kLegJointCount)
    ThrowInvalid("trial.servo.calibration_offsets_deg: " + std::to_string(o.servo.calibration_offsets_deg.size()) +
                 " values; give one per leg joint (" + std::to_string(gait::kLegJointCount) + ") or none");
  for (const auto& [name, list] : {std::pair{"gyro_bias_rad_per_s", &o.sensors.gyro_bias_rad_per_s},
                                   std::pair{"accel_bias_mps2", &o.sensors.accel_bias_mps2}})
    if (!list->empty() && list->size() != 3)
      ThrowInvalid(std::string("trial.sensors.").append(name).append(": ").append(std::to_string(list->size())).append(
          " values; give x, y and z or none"));
  if (1.0 / o.servo.control_rate_hz < o.physics.time_step_s * (1.0 - 1e-9))
    ThrowInvalid("trial.servo.control_rate_hz: the control period is shorter than the physics step");
}

FitnessOptions FitnessOptionsFromJson(const nlohmann::json& j, std::string_view path, FitnessOptions f) {
  fields::Read(j, path, f);
  return f;
}

nlohmann::json ToJson(const FitnessOptions& f) { return fields::Write(f); }

TrialOptions TrialOptionsFromJson(const nlohmann::json& j, std::string_view path, TrialOptions o) {
  fields::Read(j, path, o);
  Validate(o);
  return o;
}

nlohmann::json ToJson(const TrialOptions& o) { return fields::Write(o); }

}  // namespace evogait::sim
