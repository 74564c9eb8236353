#include <gtest/gtest.h>

#include <fstream>
#include <future>
#include <sstream>
#include <thread>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/sim/trial_json.h"
#include "evogait/engines/trial.h"
#include "local_farm.h"

namespace evogait::gateway {
namespace {

std::shared_ptr<const sim::SimModel> Nao() {
  static const auto model = sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath());
  return model;
}

gait::Genome Walking() {
  std::ifstream in(std::string(EVOGAIT_CONFIG_DIR) + "/genomes/walking.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return gait::GenomeFromJson(ParseJson(ss.str(), "walking.json"));
}

sim::TrialOptions Short(double duration_s = 1.0) {
  sim::TrialOptions o;
  o.duration_s = duration_s;
  o.settle_s = 0.2;
  return o;
}

// One job through the farm's evaluator, as the gateway runs it.
experiment::EvaluationOutcome Evaluate(LocalFarm& farm, const gait::Genome& g, const sim::TrialOptions& o,
                                       bool record) {
  return experiment::EvaluateOne(farm.evaluator(), sim::Job{g, o, {}, record});
}

}  // namespace

// An evaluation is the simulator's own result for that genome, bit for bit, from this worker.
TEST(LocalFarm, EvaluateMatchesTheSimulator) {
  LocalFarm farm(Nao(), 2, "local-test");
  const auto out = Evaluate(farm, Walking(), Short(), false);
  const auto direct = sim::EvaluateGait(*Nao(), Walking(), Short());
  EXPECT_EQ(out.result.fitness, direct.fitness);
  EXPECT_EQ(out.result.indicators.distance_m, direct.indicators.distance_m);
  EXPECT_EQ(out.result.physics_steps, direct.physics_steps);
  EXPECT_EQ(out.worker, "local-test");
  EXPECT_GT(out.wall_time_s, 0.0);  // measured, not left at its default
  EXPECT_FALSE(out.trajectory.has_value());
}

// With record the trajectory of the same trial comes back.
TEST(LocalFarm, RecordReturnsTheTrajectory) {
  LocalFarm farm(Nao(), 1, "local-test");
  const auto out = Evaluate(farm, Walking(), Short(), true);
  ASSERT_TRUE(out.trajectory.has_value());
  sim::Trajectory t;
  sim::EvaluateGait(*Nao(), Walking(), Short(), &t);
  EXPECT_EQ(sim::ToJson(*out.trajectory), sim::ToJson(t));
  EXPECT_FALSE(t.frames.empty());
}

// The farm reports one worker whose capacity is the thread count and whose counters follow the
// trials it ran.
TEST(LocalFarm, ReportsOneWorkerWithCounters) {
  LocalFarm farm(Nao(), 3, "w1");
  auto before = farm.evaluator().Workers();
  ASSERT_EQ(before.size(), 1u);
  EXPECT_EQ(before[0].worker_id, "w1");
  EXPECT_FALSE(before[0].host.empty());
  EXPECT_EQ(before[0].capacity, 3);
  EXPECT_EQ(before[0].busy, 0);
  EXPECT_EQ(before[0].completed, 0);
  EXPECT_EQ(before[0].evaluations_per_s, 0.0);
  Evaluate(farm, Walking(), Short(0.5), false);
  Evaluate(farm, Walking(), Short(0.5), false);
  const auto after = farm.evaluator().Workers();
  EXPECT_EQ(after[0].completed, 2);
  EXPECT_EQ(after[0].busy, 0);
  EXPECT_GT(after[0].evaluations_per_s, 0.0);
}

// A genome or trial the simulator would reject is refused with kInvalidArgument and not counted.
TEST(LocalFarm, RejectsInvalidRequests) {
  LocalFarm farm(Nao(), 1, "w1");
  gait::Genome bad = Walking();
  bad.frequency_hz = 99.0;
  try {
    Evaluate(farm, bad, Short(), false);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("frequency_hz"), std::string::npos);
  }
  sim::TrialOptions o = Short();
  o.duration_s = -1;
  EXPECT_THROW(Evaluate(farm, Walking(), o, false), Error);
  EXPECT_EQ(farm.evaluator().Workers()[0].completed, 0);
  EXPECT_EQ(farm.evaluator().Workers()[0].busy, 0);
}

// A farm needs a robot model.
TEST(LocalFarm, RequiresAModel) {
  EXPECT_THROW(LocalFarm(nullptr, 1, "w"), Error);
}

// Concurrent callers beyond the thread count wait for a slot and all get the same, correct result.
TEST(LocalFarm, ConcurrentCallersShareTheSlots) {
  LocalFarm farm(Nao(), 2, "w1");
  std::vector<std::future<experiment::EvaluationOutcome>> calls;
  for (int i = 0; i < 4; ++i)
    calls.push_back(std::async(std::launch::async,
                               [&] { return Evaluate(farm, Walking(), Short(0.5), false); }));
  const auto direct = sim::EvaluateGait(*Nao(), Walking(), Short(0.5));
  for (auto& c : calls) EXPECT_EQ(c.get().result.fitness, direct.fitness);
  EXPECT_EQ(farm.evaluator().Workers()[0].completed, 4);
  EXPECT_EQ(farm.evaluator().Workers()[0].busy, 0);
}

}  // namespace evogait::gateway
