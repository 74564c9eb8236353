#include "evogait/sim/indicators.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evogait::sim {
namespace {

const FallLimits kLimits{0.2, 0.8};

std::vector<TorsoSample> Line(double vx, double vy, double seconds, double dt) {
  std::vector<TorsoSample> s;
  for (int k = 0; k * dt <= seconds + 1e-12; ++k) {
    const double t = k * dt;
    s.push_back({t, 1.0 + vx * t, -2.0 + vy * t, 0.3, 0.05});
  }
  return s;
}

}  // namespace

// A straight walk at 0.2 m/s for 10 s: 2 m, 0.2 m/s, no deviation.
TEST(Indicators, StraightWalk) {
  const Indicators ind = ComputeIndicators(Line(0.2, 0.0, 10.0, 0.01), kLimits);
  EXPECT_NEAR(ind.distance_m, 2.0, 1e-9);
  EXPECT_NEAR(ind.speed_mps, 0.2, 1e-9);
  EXPECT_NEAR(ind.lateral_deviation_m, 0.0, 1e-12);
  EXPECT_NEAR(ind.accumulated_deviation_m, 0.0, 1e-12);
  EXPECT_FALSE(ind.fell);
  EXPECT_NEAR(ind.gait_time_s, 10.0, 1e-9);
}

// A linear lateral drift of 0.01 m/s: final deviation 0.1 m; the mean deviation is half that.
TEST(Indicators, LinearDriftAccumulatesHalfTheFinalDeviation) {
  const Indicators ind = ComputeIndicators(Line(0.1, -0.01, 10.0, 0.01), kLimits);
  EXPECT_NEAR(ind.lateral_deviation_m, 0.1, 1e-9);
  EXPECT_NEAR(ind.accumulated_deviation_m, 0.05, 1e-9);
}

// A sideways oscillation that ends on the line has no final deviation but a mean of 2A/pi.
TEST(Indicators, OscillationIsCaughtByAccumulatedDeviation) {
  std::vector<TorsoSample> s;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * 0.01;
    s.push_back({t, 0.05 * t, 0.03 * std::sin(M_PI * t), 0.3, 0.0});
  }
  const Indicators ind = ComputeIndicators(s, kLimits);
  EXPECT_NEAR(ind.lateral_deviation_m, 0.0, 1e-9);
  EXPECT_NEAR(ind.accumulated_deviation_m, 0.03 * 2 / M_PI, 1e-5);
}

// A torso dropping below the height limit is a fall at that sample; later samples are ignored.
TEST(Indicators, FallByHeightStopsTheTrial) {
  auto s = Line(0.1, 0.0, 5.0, 0.1);
  for (auto& p : s)
    if (p.t_s >= 2.0 - 1e-9) p.z_m = 0.1;
  const Indicators ind = ComputeIndicators(s, kLimits);
  EXPECT_TRUE(ind.fell);
  EXPECT_NEAR(ind.fall_time_s, 2.0, 1e-9);
  EXPECT_NEAR(ind.gait_time_s, 2.0, 1e-9);
  EXPECT_NEAR(ind.distance_m, 0.2, 1e-9);
}

// Tilting beyond the limit is a fall even with the torso high.
TEST(Indicators, FallByTilt) {
  auto s = Line(0.1, 0.0, 5.0, 0.1);
  s[30].tilt_rad = 0.9;
  const Indicators ind = ComputeIndicators(s, kLimits);
  EXPECT_TRUE(ind.fell);
  EXPECT_NEAR(ind.fall_time_s, s[30].t_s, 1e-12);
  EXPECT_NEAR(ind.max_tilt_deg, 0.9 * 180 / M_PI, 1e-9);
}

// Walking backwards gives a negative distance and speed; no samples give zeros.
TEST(Indicators, BackwardsAndEmpty) {
  const Indicators back = ComputeIndicators(Line(-0.05, 0.0, 4.0, 0.01), kLimits);
  EXPECT_NEAR(back.distance_m, -0.2, 1e-9);
  EXPECT_LT(back.speed_mps, 0.0);
  const Indicators none = ComputeIndicators({}, kLimits);
  EXPECT_EQ(none.gait_time_s, 0.0);
  EXPECT_FALSE(none.fell);
}

namespace {
SoleSample Flat(double x, double y, double z) {
  SoleSample s{};
  const double dx[4] = {0.08, 0.08, -0.08, -0.08}, dy[4] = {0.04, -0.04, 0.04, -0.04};
  for (int c = 0; c < 4; ++c) {
    s.x_m[static_cast<std::size_t>(c)] = x + dx[c];
    s.y_m[static_cast<std::size_t>(c)] = y + dy[c];
    s.z_m[static_cast<std::size_t>(c)] = z;
  }
  return s;
}
}  // namespace

// A foot sliding on the ground at 0.1 m/s while the other stands still: mean slip 0.05 m/s.
TEST(Artefacts, SlidingFootIsSlip) {
  ArtefactAccumulator a;
  for (int k = 0; k <= 100; ++k) a.Add(k * 0.01, Flat(0.1 * k * 0.01, 0.05, 0.0), Flat(0.0, -0.05, 0.0));
  Indicators ind;
  a.Finish(ind);
  EXPECT_NEAR(ind.foot_slip_mps, 0.05, 1e-9);
  EXPECT_EQ(ind.flight_share, 0.0);
}

// A foot lifted while it moves forward is a step, not slip.
TEST(Artefacts, LiftedFootIsNotSlip) {
  ArtefactAccumulator a;
  for (int k = 0; k <= 100; ++k) a.Add(k * 0.01, Flat(0.1 * k * 0.01, 0.05, 0.02), Flat(0.0, -0.05, 0.0));
  Indicators ind;
  a.Finish(ind);
  EXPECT_NEAR(ind.foot_slip_mps, 0.0, 1e-12);
}

// A foot rolling over its front edge keeps the touching corners still: no slip.
TEST(Artefacts, RollingIsNotSlip) {
  ArtefactAccumulator a;
  for (int k = 0; k <= 10; ++k) {
    SoleSample s = Flat(0.0, 0.0, 0.0);
    s.x_m[2] += 0.001 * k;  // the heel corners rise and move
    s.x_m[3] += 0.001 * k;
    s.z_m[2] = s.z_m[3] = 0.005 * k;
    a.Add(k * 0.01, s, Flat(0.0, -0.1, 0.0));
  }
  Indicators ind;
  a.Finish(ind);
  EXPECT_NEAR(ind.foot_slip_mps, 0.0, 1e-12);
}

// Both feet in the air for half the time: flight share one half.
TEST(Artefacts, FlightShare) {
  ArtefactAccumulator a;
  for (int k = 0; k <= 100; ++k) {
    const double z = (k > 50) ? 0.01 : 0.0;
    a.Add(k * 0.01, Flat(0, 0.05, z), Flat(0, -0.05, z));
  }
  Indicators ind;
  a.Finish(ind);
  EXPECT_NEAR(ind.flight_share, 0.5, 1e-9);
}

// Three steps of the left foot, lifted 10, 30 and 20 mm at their highest (its heel corners a
// little higher than its toes), the right foot standing: three steps, and the clearance is the
// median of the three swings' highest lowest corner, 20 mm. A foot that never clears 5 mm
// takes no step and has no clearance.
TEST(Artefacts, SwingClearanceIsTheMedianStepsHighestLift) {
  ArtefactAccumulator a;
  double t = 0.0;
  auto tick = [&](double z) {
    SoleSample left = Flat(0.0, 0.05, z);
    left.z_m[2] += 0.002;  // a heel corner, higher: the lowest corner decides
    left.z_m[3] += 0.002;
    a.Add(t, left, Flat(0.0, -0.05, 0.0));
    t += 0.01;
  };
  for (double peak : {0.010, 0.030, 0.020}) {
    for (int k = 0; k < 5; ++k) tick(0.0);
    for (int k = 1; k <= 10; ++k) tick(peak * (k <= 5 ? k / 5.0 : (10 - k) / 5.0 + 0.0001));
  }
  tick(0.0);
  Indicators ind;
  a.Finish(ind);
  EXPECT_NEAR(ind.step_frequency_hz * (t - 0.01), 3.0, 1e-9);
  EXPECT_NEAR(ind.swing_clearance_m, 0.020, 1e-12);
  ArtefactAccumulator shuffle;
  for (int k = 0; k <= 100; ++k) shuffle.Add(k * 0.01, Flat(0, 0.05, k % 10 == 5 ? 0.004 : 0.0), Flat(0, -0.05, 0.0));
  Indicators none;
  shuffle.Finish(none);
  EXPECT_EQ(none.step_frequency_hz, 0.0);
  EXPECT_EQ(none.swing_clearance_m, 0.0);
}

}  // namespace evogait::sim

namespace evogait::sim {

// Inside a 0.1 x 0.05 rectangle the signed distance is the nearest edge's; outside it is
// negative; two points (one foot's edge) have no inside.
TEST(CentreOfPressure, SignedDistanceToTheHull) {
  const std::vector<std::array<double, 2>> box = {{0, 0}, {0.1, 0}, {0.1, 0.05}, {0, 0.05}, {0.05, 0.02}};
  EXPECT_NEAR(SignedDistanceToHull({0.05, 0.025}, box), 0.025, 1e-12);
  EXPECT_NEAR(SignedDistanceToHull({0.09, 0.025}, box), 0.01, 1e-12);
  EXPECT_NEAR(SignedDistanceToHull({0.13, 0.025}, box), -0.03, 1e-12);
  EXPECT_NEAR(SignedDistanceToHull({0.13, 0.09}, box), -0.05, 1e-12);  // to the corner (0.1, 0.05)
  EXPECT_LT(SignedDistanceToHull({0.05, 0.0}, {{0, 0}, {0.1, 0}}), 0.0 + 1e-12);
}

// Samples off the ground (less than a tenth of the weight) are not counted; the share counts
// samples at least 5 mm inside, the minimum is the least margin.
TEST(CentreOfPressure, MarginAndShareOverTheTimeOnTheGround) {
  CopAccumulator acc(50.0);  // weight 50 N: counted from 5 N
  const std::vector<std::array<double, 2>> sole = {{0, 0}, {0.1, 0}, {0.1, 0.05}, {0, 0.05}};
  acc.Add({{{0.05, 0.025}}, {40.0}, sole});                      // centre: 25 mm inside
  acc.Add({{{0.0, 0.01}, {0.004, 0.03}}, {10.0, 10.0}, sole});   // CoP (0.002, 0.02): 2 mm
  acc.Add({{{0.05, 0.025}}, {4.0}, sole});                       // off the ground: not counted
  Indicators ind;
  acc.Finish(ind);
  EXPECT_NEAR(ind.cop_margin_min_m, 0.002, 1e-12);
  EXPECT_NEAR(ind.cop_within_share, 0.5, 1e-12);
  Indicators none;
  CopAccumulator(50.0).Finish(none);
  EXPECT_EQ(none.cop_margin_min_m, 0.0);
  EXPECT_EQ(none.cop_within_share, 0.0);
}

}  // namespace evogait::sim
