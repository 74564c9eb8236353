// The options' CDR form (fields_cdr.h) against the types fastddsgen generated from the IDL the
// same declarations wrote (idl/evogait_types.idl): every member lands where the generated
// type has it, and reads back to the same value.
#include "evogait/dds/fields_cdr.h"

#include <gtest/gtest.h>

#include <string>

#include "evogait/common/error.h"
#include "evogait/sim/conditions.h"
#include "evogait/sim/options.h"
#include "evogait_types.h"

namespace evogait::dds {
namespace {

sim::TrialOptions Unusual() {
  sim::TrialOptions o;
  o.engine = sim::EngineKind::kMujoco;
  o.duration_s = 12.5;
  o.seed = 0xfedcba9876543210ULL;  // beyond a signed 64-bit integer
  o.physics.time_step_s = 0.001;
  o.physics.solver_iterations = 37;
  o.physics.body_mass_scale = {1.5, 0.75, 1.0};
  o.physics.model = sim::PhysicsModel::kStopsOnly;
  o.servo.model = sim::ServoModel::kIdeal;
  o.servo.velocity_response_s = 0.004;
  o.servo.transport_delay_s = 0.015;
  o.fitness.preset = sim::FitnessPreset::kOriginal;
  o.fitness.slip_weight = 2.25;
  return o;
}

TEST(FieldsCdr, EveryMemberLandsInTheGeneratedTypesPlace) {
  const sim::TrialOptions o = Unusual();
  const auto m = ToMsg<msg::TrialOptions>(o);
  EXPECT_EQ(m.engine(), "mujoco");
  EXPECT_EQ(m.duration_s(), 12.5);
  EXPECT_EQ(m.seed(), 0xfedcba9876543210ULL);
  EXPECT_EQ(m.settle_s(), o.settle_s);
  EXPECT_EQ(m.physics().time_step_s(), 0.001);
  EXPECT_EQ(m.physics().solver_iterations(), 37);
  EXPECT_EQ(m.physics().body_mass_scale(), (std::vector<double>{1.5, 0.75, 1.0}));
  EXPECT_EQ(m.physics().model(), "stops-only");
  EXPECT_EQ(m.servo().model(), "ideal");
  EXPECT_EQ(m.servo().velocity_response_s(), 0.004);
  EXPECT_EQ(m.servo().transport_delay_s(), 0.015);
  EXPECT_EQ(m.fitness().preset(), "original");
  EXPECT_EQ(m.fitness().slip_weight(), 2.25);

  sim::RobustOptions r;
  r.conditions = 6;
  r.aggregate = sim::Aggregate::kMeanMinusKStd;
  r.ranges.solver_iterations = {5, 50};
  r.ranges.engines = {sim::EngineKind::kBullet, sim::EngineKind::kMujoco};
  const auto rm = ToMsg<msg::RobustOptions>(r);
  EXPECT_EQ(rm.conditions(), 6);
  EXPECT_EQ(rm.aggregate(), "mean_minus_k_std");
  EXPECT_EQ(rm.ranges().solver_iterations(), (std::vector<std::int64_t>{5, 50}));
  EXPECT_EQ(rm.ranges().engines(), (std::vector<std::string>{"bullet", "mujoco"}));
}

TEST(FieldsCdr, ReadsBackToTheSameValues) {
  const sim::TrialOptions o = Unusual();
  sim::TrialOptions back;
  FromMsg(ToMsg<msg::TrialOptions>(o), "trial", back);
  EXPECT_EQ(sim::ToJson(back), sim::ToJson(o));
  EXPECT_EQ(back.seed, o.seed);
  sim::RobustOptions r;
  r.conditions = 3;
  r.ranges.time_steps_s = {0.004};
  r.ranges.engines = {sim::EngineKind::kMujoco};
  sim::RobustOptions rback;
  FromMsg(ToMsg<msg::RobustOptions>(r), "robust", rback);
  EXPECT_EQ(sim::ToJson(rback), sim::ToJson(r));
}

// What a peer may send that this version does not accept is refused naming the field.
TEST(FieldsCdr, RefusesUnknownNamesAndValuesOutOfBoundsNamingTheField) {
  auto expect_refused = [](const msg::TrialOptions& m, const std::string& path) {
    sim::TrialOptions o;
    try {
      FromMsg(m, "trial", o);
      ADD_FAILURE() << "accepted; expected a refusal naming " << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  auto m = ToMsg<msg::TrialOptions>(sim::TrialOptions{});
  m.servo().model("pneumatic");
  expect_refused(m, "trial.servo.model");
  m = ToMsg<msg::TrialOptions>(sim::TrialOptions{});
  m.physics().time_step_s(0.5);
  expect_refused(m, "trial.physics.time_step_s");
  m = ToMsg<msg::TrialOptions>(sim::TrialOptions{});
  m.physics().solver_iterations(1LL << 40);  // would wrap in an int
  expect_refused(m, "trial.physics.solver_iterations");
  m = ToMsg<msg::TrialOptions>(sim::TrialOptions{});
  m.physics().body_mass_scale({1.0, 9.0});
  expect_refused(m, "trial.physics.body_mass_scale[1]");
  msg::TrialOptions blank;  // nothing filled in: no engine named
  expect_refused(blank, "trial.engine");
}

}  // namespace
}  // namespace evogait::dds
