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
// "upright": shaped for search. Fallen -> upright_credit * (time upright / duration), not 0,
//   so that early generations see a gradient towards standing longer; otherwise "paper" plus
//   upright_credit. Any gait that walks the whole trial beats any gait that falls.
// slip_weight (paper and upright): the score is divided by (1 + slip_weight * foot_slip_mps /
//   max(speed, 0.05 m/s)), penalising speed that comes from sliding feet.
#pragma once

#include "evogait/sim/indicators.h"
#include "evogait/sim/options.h"

namespace evogait::sim {

// duration_s: the planned gait time (the upright credit is relative to it).
double Fitness(const Indicators& ind, const FitnessOptions& options, double duration_s);

}  // namespace evogait::sim
