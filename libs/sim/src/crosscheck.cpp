#include "evogait/sim/crosscheck.h"

#include <algorithm>
#include <cmath>

#include "evogait/sim/trial.h"
#include "evogait/sim/trial_json.h"

namespace evogait::sim {

CrosscheckResult Crosscheck(const SimModel& model, const gait::Genome& genome, const TrialOptions& options) {
  CrosscheckResult c;
  Trajectory paths[2];
  TrialOptions o = options;
  o.engine = EngineKind::kBullet;
  c.bullet = EvaluateGait(model, genome, o, &paths[0]);
  o.engine = EngineKind::kMujoco;
  c.mujoco = EvaluateGait(model, genome, o, &paths[1]);
  Agreement& a = c.agreement;
  a.same_outcome = c.bullet.indicators.fell == c.mujoco.indicators.fell;
  if (c.bullet.indicators.speed_mps != 0.0) a.speed_ratio = c.mujoco.indicators.speed_mps / c.bullet.indicators.speed_mps;
  a.lateral_deviation_difference_m = c.mujoco.indicators.lateral_deviation_m - c.bullet.indicators.lateral_deviation_m;
  const std::size_t n = std::min(paths[0].frames.size(), paths[1].frames.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = paths[1].frames[i].position_m[0] - paths[0].frames[i].position_m[0];
    const double dy = paths[1].frames[i].position_m[1] - paths[0].frames[i].position_m[1];
    sum += dx * dx + dy * dy;
  }
  a.torso_path_rms_m = n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
  return c;
}

nlohmann::json ToJson(const CrosscheckResult& c) {
  const Agreement& a = c.agreement;
  return {{"bullet", ToJson(c.bullet)},
          {"mujoco", ToJson(c.mujoco)},
          {"agreement",
           {{"same_outcome", a.same_outcome},
            {"speed_ratio", a.speed_ratio ? nlohmann::json(*a.speed_ratio) : nlohmann::json(nullptr)},
            {"lateral_deviation_difference_m", a.lateral_deviation_difference_m},
            {"torso_path_rms_m", a.torso_path_rms_m}}}};
}

}  // namespace evogait::sim
