// Fitness of a trial from its indicators (pure). A fallen robot scores 0 in every preset.
//
// "paper": the paper's combination of speed, lineality and stability with explicit weights,
//   fitness = w_speed * max(speed_mps, 0) / (1 + w_lineality * lateral_deviation_m
//                                               + w_stability * accumulated_deviation_m)
//   so walking faster always helps and deviating always hurts, and the score is never negative.
// "original": the original authors' formula, without their defects,
//   fitness = sqrt(d^3 / t) * sqrt(1 / max(dev, 1 mm)) * 10 / (10 + dev)
//   with d = max(distance_m, 0), t = gait time, dev = lateral_deviation_m (their
//   "directionality" y0 / (y0 + |y1 - y0|) with y shifted by 10 m).
#pragma once

#include "evogait/sim/indicators.h"
#include "evogait/sim/options.h"

namespace evogait::sim {

double Fitness(const Indicators& ind, const FitnessOptions& options);

}  // namespace evogait::sim
