#include "evogait/sim/fitness.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evogait::sim {
namespace {

Indicators Walk(double speed, double lateral, double accumulated) {
  Indicators i;
  i.gait_time_s = 10.0;
  i.speed_mps = speed;
  i.distance_m = speed * 10.0;
  i.lateral_deviation_m = lateral;
  i.accumulated_deviation_m = accumulated;
  return i;
}

double Fitness10(const Indicators& i, const FitnessOptions& o) { return Fitness(i, o, 10.0); }

}  // namespace

// The paper preset: speed divided by the weighted deviations.
TEST(Fitness, PaperPresetFormula) {
  FitnessOptions o;
  EXPECT_NEAR(Fitness10(Walk(0.3, 0.1, 0.05), o), 0.3 / (1 + 2 * 0.1 + 2 * 0.05), 1e-12);
  o.lineality_weight = 0.0;
  o.stability_weight = 0.0;
  o.speed_weight = 2.0;
  EXPECT_NEAR(Fitness10(Walk(0.3, 0.1, 0.05), o), 0.6, 1e-12);
}

// Faster is better, straighter is better, backwards and fallen score zero.
TEST(Fitness, PaperPresetOrdering) {
  const FitnessOptions o;
  EXPECT_GT(Fitness10(Walk(0.3, 0.1, 0.05), o), Fitness10(Walk(0.2, 0.1, 0.05), o));
  EXPECT_GT(Fitness10(Walk(0.3, 0.05, 0.05), o), Fitness10(Walk(0.3, 0.1, 0.05), o));
  EXPECT_GT(Fitness10(Walk(0.3, 0.1, 0.02), o), Fitness10(Walk(0.3, 0.1, 0.05), o));
  EXPECT_EQ(Fitness10(Walk(-0.1, 0.0, 0.0), o), 0.0);
  Indicators fallen = Walk(0.5, 0.0, 0.0);
  fallen.fell = true;
  EXPECT_EQ(Fitness10(fallen, o), 0.0);
}

// The original authors' formula, with deviation floored at 1 mm.
TEST(Fitness, OriginalPresetFormula) {
  FitnessOptions o;
  o.preset = FitnessPreset::kOriginal;
  const double d = 2.0, t = 10.0, dev = 0.2;
  EXPECT_NEAR(Fitness10(Walk(0.2, dev, 0.0), o), std::sqrt(d * d * d / t) * std::sqrt(1 / dev) * 10 / 10.2, 1e-12);
  EXPECT_NEAR(Fitness10(Walk(0.2, 0.0, 0.0), o), std::sqrt(d * d * d / t) * std::sqrt(1000.0), 1e-9);
  Indicators fallen = Walk(0.2, dev, 0.0);
  fallen.fell = true;
  EXPECT_EQ(Fitness10(fallen, o), 0.0);
}

// The upright preset gives fallen gaits credit for time upright, and walkers always beat fallers.
TEST(Fitness, UprightPresetShapesFalls) {
  FitnessOptions o;
  o.preset = FitnessPreset::kUpright;
  Indicators early = Walk(0.5, 0, 0), late = Walk(0.5, 0, 0);
  early.fell = late.fell = true;
  early.gait_time_s = 1.0;
  late.gait_time_s = 6.0;
  EXPECT_NEAR(Fitness10(early, o), 0.001, 1e-12);
  EXPECT_NEAR(Fitness10(late, o), 0.006, 1e-12);
  const Indicators still = Walk(0.0, 0.0, 0.0);
  EXPECT_GT(Fitness10(still, o), Fitness10(late, o));
  EXPECT_NEAR(Fitness10(Walk(0.3, 0.1, 0.05), o), Fitness10(Walk(0.3, 0.1, 0.05), FitnessOptions{}) + 0.01, 1e-12);
}

// Slip weight penalises speed made by sliding feet.
TEST(Fitness, SlipWeightPenalisesSliding) {
  FitnessOptions o;
  o.slip_weight = 1.0;
  Indicators slipping = Walk(0.3, 0.0, 0.0);
  slipping.foot_slip_mps = 0.15;
  EXPECT_NEAR(Fitness10(slipping, o), 0.3 / (1.0 + 0.5), 1e-12);
  o.slip_weight = 0.0;
  EXPECT_NEAR(Fitness10(slipping, o), 0.3, 1e-12);
}

}  // namespace evogait::sim
