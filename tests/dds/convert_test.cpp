// Conversions between the core types and the DDS messages (services/dds convert.h): what a
// worker makes of a request, and what the services make of a worker's result.
#include "evogait/dds/convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "evogait/dds/participant.h"
#include "evogait/sim/indicator_table.h"
#include "evogait/sim/trial_json.h"

namespace ed = evogait::dds;
namespace msg = evogait::msg;
using evogait::Error;
using evogait::ErrorCode;

namespace {

msg::EvaluationRequest Request() {
  evogait::gait::Genome g;
  g.frequency_hz = 0.8;
  g.hip_pitch_amplitude_deg = 6.0;
  msg::EvaluationRequest r;
  r.request_id("gateway-1-1");
  r.worker_id("w");
  r.protocol_version(ed::kProtocolVersion);
  evogait::sim::Job job;
  job.genome = g;
  ed::FillRequest(job, r);
  return r;
}

ErrorCode CodeOf(const msg::EvaluationRequest& r) {
  try {
    ed::JobFromRequest(r);
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "the request was accepted";
  return ErrorCode::kInternal;
}

msg::EvaluationResult Result() {
  msg::EvaluationResult m;
  m.request_id("gateway-1-1");
  m.ok(true);
  evogait::sim::JobResult r;
  r.result.physics_steps = 5500;
  r.result.indicators.fell = true;
  ed::FillResult(r, m);
  return m;
}

// The result with indicator `name` set to `value` on the wire.
msg::EvaluationResult ResultWith(const std::string& name, double value) {
  msg::EvaluationResult m = Result();
  for (auto& i : m.indicators())
    if (i.name() == name) i.value(value);
  return m;
}

}  // namespace

// A request reads back as the job it was filled from: every option, typed, field for field.
TEST(Convert, ARequestGivesTheJobItWasFilledFrom) {
  evogait::sim::Job job;
  job.genome.frequency_hz = 0.9;
  job.options.duration_s = 3;
  job.options.engine = evogait::sim::EngineKind::kMujoco;
  job.options.seed = 0xfedcba9876543210ULL;
  job.options.physics.body_mass_scale = {1.1, 0.9};
  job.options.servo.transport_delay_s = 0.01;
  job.options.fitness.preset = evogait::sim::FitnessPreset::kUpright;
  job.robust.conditions = 4;
  job.robust.aggregate = evogait::sim::Aggregate::kMeanMinusKStd;
  job.robust.ranges.solver_iterations = {7, 30};
  job.robust.ranges.engines = {evogait::sim::EngineKind::kMujoco, evogait::sim::EngineKind::kBullet};
  msg::EvaluationRequest r = Request();
  ed::FillRequest(job, r);
  EXPECT_EQ(r.options().engine(), "mujoco");  // on the wire by name
  EXPECT_EQ(r.options().servo().transport_delay_s(), 0.01);
  const auto back = ed::JobFromRequest(r);
  EXPECT_EQ(back.genome.frequency_hz, 0.9);
  EXPECT_EQ(evogait::sim::ToJson(back.options), evogait::sim::ToJson(job.options));
  EXPECT_EQ(evogait::sim::ToJson(back.robust), evogait::sim::ToJson(job.robust));
  EXPECT_FALSE(back.record);
  // A recorded job is one nominal trial: its robust options do not travel.
  job.record = true;
  ed::FillRequest(job, r);
  EXPECT_EQ(r.robust().conditions(), 0);
  EXPECT_TRUE(ed::JobFromRequest(r).record);
}

// Another protocol version, an unknown enumeration name, a value out of its bounds and a bad
// genome are refused with the codes the worker's error result carries, naming the field.
TEST(Convert, ABadRequestIsRefusedWithItsCode) {
  auto r = Request();
  r.protocol_version(ed::kProtocolVersion - 1);
  EXPECT_EQ(CodeOf(r), ErrorCode::kUnsupportedVersion);
  r = Request();
  r.options().engine("ode");
  EXPECT_EQ(CodeOf(r), ErrorCode::kInvalidArgument);
  try {
    ed::JobFromRequest(r);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trial.engine"), std::string::npos) << e.what();
  }
  r = Request();
  r.options().physics().solver_iterations(1LL << 40);  // beyond an int: refused before narrowing
  EXPECT_EQ(CodeOf(r), ErrorCode::kInvalidArgument);
  r = Request();
  r.options().duration_s(-1);
  EXPECT_EQ(CodeOf(r), ErrorCode::kInvalidArgument);
  r = Request();
  r.robust().conditions(1000);
  EXPECT_EQ(CodeOf(r), ErrorCode::kInvalidArgument);
  r = Request();
  r.robust().ranges().engines({"bullet", "havok"});
  try {
    ed::JobFromRequest(r);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robust.ranges.engines[1]"), std::string::npos) << e.what();
  }
  r = Request();
  msg::EvaluationRequest blank;  // every member zero or empty: no engine named
  blank.protocol_version(ed::kProtocolVersion);
  blank.genes(r.genes());
  EXPECT_EQ(CodeOf(blank), ErrorCode::kInvalidArgument);
  r = Request();
  auto genes = r.genes();
  genes.swing_amplitude(1e9);
  r.genes(genes);
  EXPECT_EQ(CodeOf(r), ErrorCode::kInvalidArgument);
}

// A result carries the trajectory and every condition's outcome, typed, and reads back to them.
TEST(Convert, AResultCarriesTheTrajectoryAndTheConditions) {
  evogait::sim::JobResult r;
  r.result.fitness = 0.5;
  evogait::sim::Trajectory t;
  t.rate_hz = 50;
  t.gait_start_s = 1;
  evogait::sim::TrajectoryFrame f{};
  f.t_s = 0.02;
  f.position_m[2] = 0.31;
  f.orientation_wxyz[0] = 1;
  f.joint_angles_rad[3] = 0.25;
  f.target_rad[11] = -0.125;
  t.frames = {f, f};
  r.trajectory = t;
  evogait::sim::Condition c;
  c.engine = evogait::sim::EngineKind::kMujoco;
  c.solver_iterations = 30;
  c.body_mass_scale = {1.05, 0.95};
  c.actuator = evogait::sim::ActuatorDraw{};
  c.actuator->backlash_deg = 1.25;
  c.actuator->calibration_offsets_deg.assign(12, -0.5);
  evogait::sim::Condition own;  // the trial's own engine, no nao-dc draw
  r.conditions = {c, own};
  evogait::sim::TrialResult cr;
  cr.fitness = 0.25;
  r.condition_results = {cr, r.result};
  msg::EvaluationResult m;
  m.request_id("x");
  ed::FillResult(r, m);
  const auto back = ed::JobResultFromMsg(m);
  ASSERT_TRUE(back.trajectory);
  EXPECT_EQ(evogait::sim::ToJson(*back.trajectory), evogait::sim::ToJson(t));
  ASSERT_EQ(back.conditions.size(), 2u);
  EXPECT_EQ(evogait::sim::ToJson(back.conditions[0]), evogait::sim::ToJson(c));
  EXPECT_FALSE(back.conditions[1].engine.has_value());
  ASSERT_TRUE(back.conditions[0].actuator.has_value());
  EXPECT_EQ(back.conditions[0].actuator->backlash_deg, 1.25);
  EXPECT_FALSE(back.conditions[1].actuator.has_value());
  EXPECT_EQ(back.condition_results[0].fitness, 0.25);
  // A frame with another joint count is another version's.
  m.trajectory()[0].frames()[1].joint_angles_rad().pop_back();
  try {
    ed::JobResultFromMsg(m);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUnsupportedVersion);
  }
  // No recording: no trajectory.
  r.trajectory.reset();
  ed::FillResult(r, m);
  EXPECT_FALSE(ed::JobResultFromMsg(m).trajectory);
}

// A result reads back to the indicators the worker filled in.
TEST(Convert, AResultReadsBack) {
  const auto r = ed::ResultFromMsg(Result());
  EXPECT_EQ(r.physics_steps, 5500);
  EXPECT_TRUE(r.indicators.fell);
}

// fuzz/dds_result_fuzz: a count of 1.35617e+248 on the wire was converted to long long, which is
// undefined behaviour; a count or flag that is not one is refused as another protocol's.
TEST(Convert, ACountOrFlagThatIsNotOneIsRefused) {
  for (const auto& [name, value] :
       std::initializer_list<std::pair<std::string, double>>{{"physics_steps", 1.35617e+248},
                                                             {"physics_steps", 0.5},
                                                             {"physics_steps", std::nan("")},
                                                             {"fell", 0.5},
                                                             {"fell", -1.0}}) {
    SCOPED_TRACE(name + " = " + std::to_string(value));
    try {
      ed::ResultFromMsg(ResultWith(name, value));
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kUnsupportedVersion);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos);
    }
  }
  EXPECT_EQ(ed::ResultFromMsg(ResultWith("physics_steps", 0x1p53)).physics_steps, 1LL << 53);
}

// Every error code travels over DDS and back as itself, so a refusal maps onto the same exit
// code and HTTP status in every service.
TEST(Convert, EveryErrorCodeTravelsAsItself) {
  for (ErrorCode c : evogait::kErrorCodes) EXPECT_EQ(ed::FromMsg(ed::ToMsg(c)), c) << evogait::ToString(c);
  EXPECT_EQ(ed::FromMsg(msg::ERROR_NONE), ErrorCode::kInternal);  // a refusal without a code
}

// The generated GaitGenes holds each gene under its own name, and reads back bit for bit.
TEST(Convert, TheGenesLandUnderTheirNames) {
  evogait::gait::Genome g;
  g.frequency_hz = 0.7;
  g.hip_pitch_amplitude_deg = 11.5;
  g.hip_pitch_offset_deg = -20.25;
  g.knee_pitch_amplitude_deg = 13;
  g.knee_pitch_phase_rad = -1.25;
  g.knee_pitch_offset_deg = 30.5;
  g.ankle_pitch_amplitude_deg = 7.75;
  g.ankle_pitch_phase_rad = 2.5;
  g.ankle_pitch_offset_deg = -12;
  g.swing_amplitude = 42.125;
  const msg::GaitGenes m = ed::ToMsg(g);
  EXPECT_EQ(m.frequency_hz(), 0.7);
  EXPECT_EQ(m.hip_pitch_offset_deg(), -20.25);
  EXPECT_EQ(m.knee_pitch_phase_rad(), -1.25);
  EXPECT_EQ(m.ankle_pitch_offset_deg(), -12);
  EXPECT_EQ(m.swing_amplitude(), 42.125);
  EXPECT_EQ(evogait::gait::ToVector(ed::FromMsg(m)), evogait::gait::ToVector(g));
}
