#include "evogait/sim/trial_json.h"

#include <gtest/gtest.h>

namespace evogait::sim {

// The result JSON carries every indicator the CLI promises, at full precision.
TEST(TrialJson, ResultHasEveryIndicator) {
  TrialResult r;
  r.indicators.distance_m = 1.0 / 3.0;
  r.indicators.fell = true;
  r.indicators.fall_time_s = 2.5;
  r.fitness = 0.0;
  r.sim_time_s = 3.5;
  const auto j = ToJson(r);
  for (const char* key : {"distance_m", "speed_mps", "lateral_deviation_m", "accumulated_deviation_m",
                          "fell", "fall_time_s", "sim_time_s", "fitness"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["distance_m"].get<double>(), 1.0 / 3.0);
  EXPECT_TRUE(j["fell"].get<bool>());
}

// The trajectory JSON names the joints and keeps one entry per frame.
TEST(TrialJson, TrajectoryFrames) {
  Trajectory t;
  t.rate_hz = 50;
  t.frames.resize(3);
  t.frames[2].joint_angles_rad[3] = 0.25;
  const auto j = ToJson(t);
  EXPECT_EQ(j["frames"].size(), 3u);
  EXPECT_EQ(j["joint_names"][3], "LKneePitch");
  EXPECT_EQ(j["frames"][2]["joint_angles_rad"][3].get<double>(), 0.25);
}

}  // namespace evogait::sim
