#include "evogait/experiment/crosscheck.h"

#include <optional>

#include "evogait/common/error.h"
#include "evogait/sim/trial_json.h"

namespace evogait::experiment {

std::vector<EvaluationJob> CrosscheckJobs(const gait::Genome& genome, const sim::TrialOptions& options) {
  std::vector<EvaluationJob> jobs(2);
  for (int k = 0; k < 2; ++k) {
    jobs[k].genome = genome;
    jobs[k].options = options;
    jobs[k].options.engine = k == 0 ? sim::EngineKind::kBullet : sim::EngineKind::kMujoco;
    jobs[k].record = true;
    jobs[k].individual = k;
  }
  return jobs;
}

sim::CrosscheckResult CrosscheckOf(const EvaluationOutcome& bullet, const EvaluationOutcome& mujoco) {
  if (!bullet.trajectory || !mujoco.trajectory)
    throw Error(ErrorCode::kInternal, "crosscheck: a recorded trial came back without its trajectory");
  sim::CrosscheckResult c;
  c.bullet = bullet.result;
  c.mujoco = mujoco.result;
  c.agreement = sim::Compare(c.bullet, *bullet.trajectory, c.mujoco, *mujoco.trajectory);
  return c;
}

sim::CrosscheckResult Crosscheck(Evaluator& evaluator, const gait::Genome& genome, const sim::TrialOptions& options) {
  std::optional<EvaluationOutcome> out[2];
  evaluator.Evaluate(CrosscheckJobs(genome, options), [&](std::size_t i, const EvaluationOutcome& o) { out[i] = o; });
  if (!out[0] || !out[1]) throw Error(ErrorCode::kInternal, "crosscheck: the evaluator returned without both trials");
  return CrosscheckOf(*out[0], *out[1]);
}

store::CrosscheckRow CrosscheckRowOf(std::int64_t evaluation_id, const sim::CrosscheckResult& c) {
  store::CrosscheckRow row;
  row.evaluation_id = evaluation_id;
  row.bullet_json = sim::ToJson(c.bullet).dump();
  row.mujoco_json = sim::ToJson(c.mujoco).dump();
  row.agreement_json = sim::ToJson(c.agreement).dump();
  return row;
}

}  // namespace evogait::experiment
