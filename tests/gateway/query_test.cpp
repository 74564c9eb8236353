// The gateway's parsing of query values and request bodies (query.h), without a server.
#include "query.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"

namespace evogait::gateway {
namespace {

using nlohmann::json;

json Genome() {
  return {{"frequency_hz", 2.0},          {"hip_pitch_amplitude_deg", 10.0}, {"hip_pitch_offset_deg", -20.0},
          {"knee_pitch_amplitude_deg", 5.0}, {"knee_pitch_phase_rad", 0.5},  {"knee_pitch_offset_deg", 40.0},
          {"ankle_pitch_amplitude_deg", 5.0}, {"ankle_pitch_phase_rad", 0.0}, {"ankle_pitch_offset_deg", -20.0},
          {"swing_amplitude", 10.0}};
}

std::string ErrorOf(const json& body) {
  try {
    ParseEvaluateRequest(body);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Query, AnEvaluationBodyWithItsEngineAndRecord) {
  const auto r = ParseEvaluateRequest({{"genome", Genome()}, {"trial", {{"duration_s", 3}}}, {"engine", "mujoco"},
                                       {"record", true}});
  EXPECT_EQ(r.genome.hip_pitch_amplitude_deg, 10.0);
  EXPECT_EQ(r.trial.duration_s, 3.0);
  EXPECT_EQ(r.trial.engine, sim::EngineKind::kMujoco);
  EXPECT_TRUE(r.record);
  const auto plain = ParseEvaluateRequest({{"genome", Genome()}});
  EXPECT_EQ(plain.trial.duration_s, 10.0);
  EXPECT_EQ(plain.trial.engine, sim::EngineKind::kBullet);
  EXPECT_FALSE(plain.record);
}

TEST(Query, ABadEvaluationBodyNamesTheField) {
  EXPECT_EQ(ErrorOf(json::object()), "genome: missing field");
  EXPECT_EQ(ErrorOf({{"genome", Genome()}, {"trials", 1}}), "trials: unknown field");
  EXPECT_EQ(ErrorOf({{"genome", Genome()}, {"engine", "ode"}}), "engine: unknown value \"ode\" (expected \"bullet\" or \"mujoco\")");
  EXPECT_EQ(ErrorOf({{"genome", Genome()}, {"trial", {{"duration_s", 61}}}}), "trial.duration_s: at most 60 s per trial");
  EXPECT_EQ(ErrorOf({{"genome", Genome()}, {"record", "yes"}}), "record: expected true or false");
  // The engine given at the top level is checked against the trial's servo like the trial's own.
  EXPECT_NE(ErrorOf({{"genome", Genome()}, {"engine", "mujoco"}, {"trial", {{"servo", {{"model", "constraint"}}}}}})
                .find("trial.servo.model"),
            std::string::npos);
}

}  // namespace
}  // namespace evogait::gateway
