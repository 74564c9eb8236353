#include "evogait/sim/fitness.h"

#include <algorithm>
#include <cmath>

namespace evogait::sim {

double Fitness(const Indicators& ind, const FitnessOptions& o, double duration_s) {
  const double upright = duration_s > 0.0 ? std::clamp(ind.gait_time_s / duration_s, 0.0, 1.0) : 0.0;
  if (o.preset == FitnessPreset::kUpright && ind.fell) return o.upright_credit * upright;
  if (ind.fell || ind.gait_time_s <= 0.0) return 0.0;
  switch (o.preset) {
    case FitnessPreset::kPaper:
    case FitnessPreset::kUpright: {
      const double speed = std::max(ind.speed_mps, 0.0);
      const double slip = 1.0 + o.slip_weight * ind.foot_slip_mps / std::max(speed, 0.05);
      const double paper = o.speed_weight * speed /
                           (1.0 + o.lineality_weight * ind.lateral_deviation_m +
                            o.stability_weight * ind.accumulated_deviation_m) /
                           slip;
      return o.preset == FitnessPreset::kUpright ? paper + o.upright_credit : paper;
    }
    case FitnessPreset::kOriginal: {
      const double d = std::max(ind.distance_m, 0.0);
      const double dev = std::max(ind.lateral_deviation_m, 1e-3);
      const double directionality = 10.0 / (10.0 + ind.lateral_deviation_m);
      return std::sqrt(d * d * d / ind.gait_time_s) * std::sqrt(1.0 / dev) * directionality;
    }
  }
  return 0.0;
}

}  // namespace evogait::sim
