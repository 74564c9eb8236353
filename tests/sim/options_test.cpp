#include "evogait/sim/options.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"

namespace evogait::sim {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    TrialOptionsFromJson(nlohmann::json::parse(text), "trial");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Defaults are valid and keep the physics step at or below 2 ms.
TEST(TrialOptions, DefaultsAreValid) {
  TrialOptions o;
  EXPECT_NO_THROW(Validate(o));
  EXPECT_LE(o.physics.time_step_s, 0.002);
  EXPECT_EQ(o.duration_s, 10.0);
}

// JSON overrides apply and round-trip through ToJson.
TEST(TrialOptions, JsonRoundTrip) {
  const TrialOptions o = TrialOptionsFromJson(nlohmann::json::parse(
      R"({"duration_s": 4, "physics": {"time_step_s": 0.001, "solver_iterations": 20},
          "fitness": {"preset": "original"}})"));
  EXPECT_EQ(o.duration_s, 4.0);
  EXPECT_EQ(o.physics.solver_iterations, 20);
  EXPECT_EQ(o.fitness.preset, FitnessPreset::kOriginal);
  const TrialOptions back = TrialOptionsFromJson(ToJson(o));
  EXPECT_EQ(back.physics.time_step_s, 0.001);
  EXPECT_EQ(back.fitness.preset, FitnessPreset::kOriginal);
}

// Seeds use the full unsigned 64-bit range and survive the JSON round trip.
TEST(TrialOptions, SeedRoundTripsFullRange) {
  TrialOptions o;
  o.seed = 0xfedcba9876543210ULL;
  EXPECT_EQ(TrialOptionsFromJson(nlohmann::json::parse(ToJson(o).dump())).seed, o.seed);
}

// Bad values are rejected with the field's full name.
TEST(TrialOptions, ErrorsNameTheField) {
  EXPECT_NE(ErrorOf(R"({"duration_s": -1})").find("trial.duration_s"), std::string::npos);
  EXPECT_EQ(ErrorOf(R"({"physics": {"step": 1}})"), "trial.physics.step: unknown field");
  EXPECT_NE(ErrorOf(R"({"physics": {"solver_iterations": 0}})").find("solver_iterations"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"fitness": {"preset": "fast"}})").find("trial.fitness.preset"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"servo": {"control_rate_hz": 1000}, "physics": {"time_step_s": 0.004}})")
                .find("control_rate_hz"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(R"({"seed": -3})"), "trial.seed: must be >= 0");
  EXPECT_NE(ErrorOf(R"({"servo": {"model": "implicit"}})").find("trial.servo.model"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"physics": {"model": "soft"}})").find("trial.physics.model"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"servo": {"armature_kg_m2": -0.01}})").find("trial.servo.armature_kg_m2"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(R"({"engine": "mujoco", "servo": {"model": "constraint"}})").find("trial.servo.model"),
      std::string::npos);
  EXPECT_NE(ErrorOf(R"({"servo": {"velocity_response_s": -0.001}})")
                .find("trial.servo.velocity_response_s"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"servo": {"model": "constraint", "velocity_response_s": 0.002}})")
                .find("given only when the servo model is \"ideal\""),
            std::string::npos);
}

// The servo's response time: 2 ms by default, always in the explicit servo's JSON; 0 (one step,
// the law before) and other values round-trip. The constraint servo has none: its JSON leaves it
// out and still reads back, and a response time given with it is refused.
TEST(TrialOptions, ServoResponseTime) {
  const TrialOptions d;
  EXPECT_EQ(d.servo.velocity_response_s, 0.002);
  EXPECT_EQ(ToJson(d)["servo"]["velocity_response_s"], 0.002);
  const TrialOptions old_law =
      TrialOptionsFromJson(nlohmann::json::parse(R"({"servo": {"velocity_response_s": 0}})"));
  EXPECT_EQ(old_law.servo.velocity_response_s, 0.0);
  EXPECT_EQ(ToJson(old_law)["servo"]["velocity_response_s"], 0.0);
  EXPECT_EQ(TrialOptionsFromJson(ToJson(old_law)).servo.velocity_response_s, 0.0);
  const TrialOptions slow =
      TrialOptionsFromJson(nlohmann::json::parse(R"({"servo": {"velocity_response_s": 0.005}})"));
  EXPECT_EQ(TrialOptionsFromJson(ToJson(slow)).servo.velocity_response_s, 0.005);

  const TrialOptions rows =
      TrialOptionsFromJson(nlohmann::json::parse(R"({"servo": {"model": "constraint"}})"));
  EXPECT_FALSE(ToJson(rows)["servo"].contains("velocity_response_s"));
  EXPECT_EQ(TrialOptionsFromJson(ToJson(rows)).servo.model, ServoModel::kConstraint);
  EXPECT_NE(ErrorOf(R"({"servo": {"model": "constraint", "velocity_response_s": 0}})")
                .find("trial.servo.velocity_response_s: given only when the servo model is \"ideal\""),
            std::string::npos);
}

// The servo's model and armature: the ideal servo with 0.02 kg·m² by default
// (docs/concepts/actuators.md), the constraint rows on request; both round-trip.
TEST(TrialOptions, ServoModelAndArmature) {
  const TrialOptions d;
  EXPECT_EQ(d.servo.model, ServoModel::kIdeal);
  EXPECT_EQ(ModeOf(d.servo.model), ServoMode::kExplicit);
  EXPECT_TRUE(TorqueSpeedLimit(d.servo.model));
  EXPECT_EQ(d.servo.armature_kg_m2, 0.02);
  const TrialOptions o = TrialOptionsFromJson(
      nlohmann::json::parse(R"({"servo": {"model": "constraint-flat", "armature_kg_m2": 0}})"));
  EXPECT_EQ(o.servo.model, ServoModel::kConstraintFlat);
  EXPECT_EQ(ModeOf(o.servo.model), ServoMode::kConstraint);
  EXPECT_FALSE(TorqueSpeedLimit(o.servo.model));
  EXPECT_EQ(o.servo.armature_kg_m2, 0.0);
  const nlohmann::json j = ToJson(o);
  EXPECT_EQ(j["servo"]["model"], "constraint-flat");
  const TrialOptions back = TrialOptionsFromJson(j);
  EXPECT_EQ(back.servo.model, ServoModel::kConstraintFlat);
  EXPECT_EQ(back.servo.armature_kg_m2, 0.0);
}

// The physics models say which joints stop and which bodies collide.
TEST(TrialOptions, PhysicsModels) {
  PhysicsOptions p;
  EXPECT_TRUE(HardStops(p));
  EXPECT_TRUE(LegCollisions(p));
  p.model = PhysicsModel::kStopsOnly;
  EXPECT_TRUE(HardStops(p));
  EXPECT_FALSE(LegCollisions(p));
  p.model = PhysicsModel::kFreeJoints;
  EXPECT_FALSE(HardStops(p));
  EXPECT_FALSE(LegCollisions(p));
  const TrialOptions o = TrialOptionsFromJson(nlohmann::json::parse(R"({"physics": {"model": "stops-only"}})"));
  EXPECT_EQ(o.physics.model, PhysicsModel::kStopsOnly);
  EXPECT_EQ(ToJson(o)["physics"]["model"], "stops-only");
}

// Options written before the models had names (stored experiments, old option files) read as
// the model their switches name; a combination that is no model is refused naming the models.
TEST(TrialOptions, TheSwitchesOfOlderVersionsReadAsTheirModel) {
  struct Case {
    const char* json;
    PhysicsModel physics;
    ServoModel servo;
  };
  const Case cases[] = {
      {R"({"physics": {"hard_stops": true, "leg_collisions": true}, "servo": {"mode": "explicit", "torque_speed_limit": true}})",
       PhysicsModel::kCurrent, ServoModel::kIdeal},
      {R"({"physics": {"leg_collisions": false}, "servo": {"mode": "constraint"}})", PhysicsModel::kStopsOnly,
       ServoModel::kConstraint},
      {R"({"physics": {"hard_stops": false, "leg_collisions": false}, "servo": {"mode": "constraint", "torque_speed_limit": false}})",
       PhysicsModel::kFreeJoints, ServoModel::kConstraintFlat},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.json);
    const TrialOptions o = TrialOptionsFromJson(nlohmann::json::parse(c.json));
    EXPECT_EQ(o.physics.model, c.physics);
    EXPECT_EQ(o.servo.model, c.servo);
    EXPECT_FALSE(ToJson(o)["physics"].contains("hard_stops"));  // written as today's form
  }
  EXPECT_NE(ErrorOf(R"({"physics": {"hard_stops": false}})").find("no named physics model"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"servo": {"torque_speed_limit": false}})").find("no named servo model"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"servo": {"mode": "constraint", "model": "ideal"}})").find("trial.servo.model"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"physics": {"hard_stops": 1}})").find("trial.physics.hard_stops"), std::string::npos);
}

}  // namespace evogait::sim
