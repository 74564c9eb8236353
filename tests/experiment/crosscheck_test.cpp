#include "evogait/experiment/crosscheck.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "evogait/common/error.h"
#include "evogait/engines/trial.h"
#include "evogait/local_evaluator/local_evaluator.h"
#include "evogait/sim/trial_json.h"
#include "sim_test_util.h"

namespace evogait::experiment {
namespace {

using ::GenomeFile;
using ::Nao;

TEST(Crosscheck, TheJobsAreOneRecordedTrialPerEngine) {
  sim::TrialOptions o;
  o.engine = sim::EngineKind::kMujoco;  // ignored
  o.duration_s = 2.5;
  const auto jobs = CrosscheckJobs(gait::Genome{}, o);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].options.engine, sim::EngineKind::kBullet);
  EXPECT_EQ(jobs[1].options.engine, sim::EngineKind::kMujoco);
  for (const auto& j : jobs) {
    EXPECT_TRUE(j.record);
    EXPECT_EQ(j.options.duration_s, 2.5);
  }
}

// Both engines on the same timeline, through the in-process evaluator; each engine's result is
// the lone trial's in that engine.
TEST(Crosscheck, RunsBothEnginesOnAnEvaluator) {
  sim::TrialOptions o;
  o.duration_s = 1.0;
  const gait::Genome standing = GenomeFile("standing.json");
  LocalEvaluator evaluator(Nao(), 2, "test");
  const auto c = Crosscheck(evaluator, standing, o);
  EXPECT_EQ(c.bullet.physics_steps, c.mujoco.physics_steps);
  EXPECT_TRUE(c.agreement.same_outcome);
  EXPECT_LT(c.agreement.torso_path_rms_m, 0.01);  // standing still in both
  o.engine = sim::EngineKind::kMujoco;
  EXPECT_EQ(c.mujoco.indicators.distance_m, sim::EvaluateGait(*Nao(), standing, o).indicators.distance_m);
  const auto row = CrosscheckRowOf(7, c);
  EXPECT_EQ(row.evaluation_id, 7);
  EXPECT_TRUE(nlohmann::json::parse(row.agreement_json).contains("speed_ratio"));
  EXPECT_TRUE(nlohmann::json::parse(row.mujoco_json).contains("foot_slip_mps"));
}

TEST(Crosscheck, AnOutcomeWithoutItsTrajectoryIsAnError) {
  EvaluationOutcome recorded, bare;
  recorded.trajectory = sim::Trajectory{};
  EXPECT_THROW(CrosscheckOf(recorded, bare), Error);
  EXPECT_THROW(CrosscheckOf(bare, recorded), Error);
  EXPECT_NO_THROW(CrosscheckOf(recorded, recorded));
}

}  // namespace
}  // namespace evogait::experiment
