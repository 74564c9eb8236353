#include "evogait/sim/trial_json.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"

namespace evogait::sim {

// The result JSON carries every indicator the CLI promises, at full precision.
TEST(TrialJson, ResultHasEveryIndicator) {
  TrialResult r;
  r.indicators.distance_m = 1.0 / 3.0;
  r.indicators.speed_mps = 0.125;
  r.indicators.lateral_deviation_m = 0.0625;
  r.indicators.accumulated_deviation_m = 0.03125;
  r.indicators.fell = true;
  r.indicators.fall_time_s = 2.5;
  r.indicators.gait_time_s = 2.5;
  r.indicators.max_tilt_deg = 51.5;
  r.indicators.min_torso_height_m = 0.19;
  r.indicators.foot_slip_mps = 0.0078125;
  r.indicators.flight_share = 0.25;
  r.indicators.step_frequency_hz = 3.75;
  r.indicators.step_length_m = 0.046875;
  r.indicators.swing_clearance_m = 0.0234375;
  r.indicators.mechanical_work_j = 12.5;
  r.indicators.cost_of_transport = 1.5;
  r.fitness = 0.0;
  r.sim_time_s = 3.5;
  r.physics_steps = 1750;
  r.indicators.cop_margin_min_m = 0.0078125;
  r.indicators.cop_within_share = 0.875;
  const auto j = ToJson(r);
  // All twenty-one indicators by name, with the values set above, and nothing else.
  EXPECT_EQ(j.size(), 21u) << j.dump();
  EXPECT_EQ(j["cop_margin_min_m"].get<double>(), 0.0078125);
  EXPECT_EQ(j["cop_within_share"].get<double>(), 0.875);
  EXPECT_EQ(j["swing_clearance_m"].get<double>(), 0.0234375);
  EXPECT_EQ(j["distance_m"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["speed_mps"].get<double>(), 0.125);
  EXPECT_EQ(j["lateral_deviation_m"].get<double>(), 0.0625);
  EXPECT_EQ(j["accumulated_deviation_m"].get<double>(), 0.03125);
  EXPECT_TRUE(j["fell"].get<bool>());
  EXPECT_EQ(j["fall_time_s"].get<double>(), 2.5);
  EXPECT_EQ(j["gait_time_s"].get<double>(), 2.5);
  EXPECT_EQ(j["sim_time_s"].get<double>(), 3.5);
  EXPECT_EQ(j["max_tilt_deg"].get<double>(), 51.5);
  EXPECT_EQ(j["min_torso_height_m"].get<double>(), 0.19);
  EXPECT_EQ(j["physics_steps"].get<long long>(), 1750);
  EXPECT_EQ(j["foot_slip_mps"].get<double>(), 0.0078125);
  EXPECT_EQ(j["flight_share"].get<double>(), 0.25);
  EXPECT_EQ(j["step_frequency_hz"].get<double>(), 3.75);
  EXPECT_EQ(j["step_length_m"].get<double>(), 0.046875);
  EXPECT_EQ(j["mechanical_work_j"].get<double>(), 12.5);
  EXPECT_EQ(j["cost_of_transport"].get<double>(), 1.5);
  EXPECT_EQ(j["fitness"].get<double>(), 0.0);
}

// Reading back: every indicator is required, of the right type, and unknown keys are refused.
TEST(TrialJson, ResultFromJsonIsStrict) {
  TrialResult r;
  r.indicators.distance_m = 0.5;
  r.physics_steps = 10;
  auto j = ToJson(r);
  EXPECT_EQ(TrialResultFromJson(j, "r").indicators.distance_m, 0.5);
  auto missing = j;
  missing.erase("flight_share");
  EXPECT_THROW(TrialResultFromJson(missing, "r"), Error);
  auto extra = j;
  extra["toe_deg"] = 1;
  EXPECT_THROW(TrialResultFromJson(extra, "r"), Error);
  auto wrong = j;
  wrong["fell"] = 1;
  EXPECT_THROW(TrialResultFromJson(wrong, "r"), Error);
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

// The targets the trial commanded go with the frames, one array per frame, and read back; a
// recording without them, or with one too few, is refused.
TEST(TrialJson, TrajectoryTargetsReadBack) {
  Trajectory t;
  t.rate_hz = 50;
  t.gait_start_s = 1.0;
  t.frames.resize(2);
  t.frames[1].t_s = 0.02;
  t.frames[1].orientation_wxyz[0] = 1.0;
  t.frames[1].target_rad[5] = -0.125;
  const auto j = ToJson(t);
  ASSERT_EQ(j["targets_rad"].size(), 2u);
  EXPECT_EQ(j["targets_rad"][1][5].get<double>(), -0.125);
  const Trajectory back = TrajectoryFromJson(j, "t");
  EXPECT_EQ(back.frames[1].target_rad, t.frames[1].target_rad);
  EXPECT_EQ(back.frames[1].t_s, 0.02);
  auto none = j;
  none.erase("targets_rad");
  EXPECT_THROW(TrajectoryFromJson(none, "t"), Error);
  auto short_by_one = j;
  short_by_one["targets_rad"].erase(1);
  EXPECT_THROW(TrajectoryFromJson(short_by_one, "t"), Error);
}

}  // namespace evogait::sim
