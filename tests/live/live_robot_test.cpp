#include "evogait/live/live_robot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/engines/trial.h"

namespace evogait::live {
namespace {

std::shared_ptr<const sim::SimModel> WholeNao() {
  static const auto m =
      sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath(), sim::Scope::kWholeBody);
  return m;
}

gait::Genome GenomeFile(const std::string& name) {
  std::ifstream in(std::string(EVOGAIT_CONFIG_DIR) + "/genomes/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return gait::GenomeFromJson(ParseJson(ss.str(), name));
}

double Angle(const LiveRobot& r, const std::string& joint) {
  const auto j = r.Joints();
  for (std::size_t i = 0; i < j.names.size(); ++i)
    if (j.names[i] == joint) return j.position_rad[i];
  ADD_FAILURE() << "no joint " << joint;
  return NAN;
}

void RunFor(LiveRobot& r, double seconds) {
  const auto ticks = static_cast<long long>(std::llround(seconds / r.control_period_s()));
  for (long long k = 0; k < ticks; ++k) r.Tick();
}

void ExpectRefused(const std::function<void()>& f, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "accepted; expected a refusal mentioning " << words;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

// Every revolute joint of the URDF is reported under its name; the robot stands at 100 Hz.
TEST(LiveRobot, ReportsEveryJointAndStands) {
  LiveRobot r(WholeNao(), {});
  EXPECT_DOUBLE_EQ(r.control_period_s(), 0.01);
  const auto j = r.Joints();
  std::vector<std::string> expected;
  for (const auto& joint : WholeNao()->robot().joints())
    if (joint.type == robot::JointType::kRevolute) expected.push_back(joint.name);
  std::sort(expected.begin(), expected.end());
  auto names = j.names;
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, expected);
  EXPECT_EQ(j.position_rad.size(), names.size());
  EXPECT_EQ(j.velocity_rad_per_s.size(), names.size());
  EXPECT_EQ(j.effort_n_m.size(), names.size());
  RunFor(r, 2.0);
  EXPECT_NEAR(r.time_s(), 2.0, 1e-9);
  EXPECT_GT(r.TorsoPose().translation().z(), 0.28);
  // At rest the IMU measures gravity, upwards in the torso frame, and no rotation.
  const auto imu = r.Imu();
  EXPECT_NEAR(imu.linear_acceleration_mps2.z(), 9.81, 0.3);
  EXPECT_LT(imu.angular_velocity_rad_per_s.norm(), 0.05);
  EXPECT_LT(imu.orientation.angularDistance(Eigen::Quaterniond(r.TorsoPose().linear())), 1e-9);
}

// A head yaw of +0.5 rad is reached, no faster than the joint's maximum speed allows.
TEST(LiveRobot, HeadReachesItsTargetAtTheJointsSpeed) {
  LiveRobot r(WholeNao(), {});
  r.CommandHead(HeadMode::kPosition, 0.5, 0.0);
  const double vmax = WholeNao()
                          ->limits()[static_cast<std::size_t>(WholeNao()->BodyOfJoint("HeadYaw"))]
                          .velocity_rad_per_s;
  const double fastest_s = 0.5 / vmax;
  RunFor(r, fastest_s / 2.0);
  EXPECT_LT(Angle(r, "HeadYaw"), 0.5 * 0.5 + 0.02);
  RunFor(r, 0.5);
  EXPECT_NEAR(Angle(r, "HeadYaw"), 0.5, 0.01);
}

// Velocity mode moves the head at the commanded speed until the next command, and stops at
// the joint's limit.
TEST(LiveRobot, HeadVelocityModeHoldsItsSpeedAndStopsAtTheLimit) {
  LiveRobot r(WholeNao(), {});
  r.CommandHead(HeadMode::kVelocity, 0.4, 0.0);
  RunFor(r, 1.0);
  EXPECT_NEAR(Angle(r, "HeadYaw"), 0.4, 0.03);
  RunFor(r, 6.0);
  const double upper =
      WholeNao()->limits()[static_cast<std::size_t>(WholeNao()->BodyOfJoint("HeadYaw"))].upper_rad;
  EXPECT_NEAR(Angle(r, "HeadYaw"), upper, 0.02);
  r.CommandHead(HeadMode::kPosition, 0.0, 0.2);
  RunFor(r, 1.0);
  EXPECT_NEAR(Angle(r, "HeadYaw"), 0.0, 0.01);
  EXPECT_NEAR(Angle(r, "HeadPitch"), 0.2, 0.01);
}

// setAngles' fraction of maximum speed bounds how fast the joint gets there.
TEST(LiveRobot, FractionOfMaximumSpeedSlowsTheJoint) {
  LiveRobot r(WholeNao(), {});
  const double start = Angle(r, "LShoulderPitch");
  const double vmax =
      WholeNao()
          ->limits()[static_cast<std::size_t>(WholeNao()->BodyOfJoint("LShoulderPitch"))]
          .velocity_rad_per_s;
  r.SetAngles({"LShoulderPitch"}, {0.0}, 0.1);
  RunFor(r, 0.5);
  const double moved = start - Angle(r, "LShoulderPitch");
  EXPECT_GT(moved, 0.1 * vmax * 0.5 * 0.7);
  EXPECT_LT(moved, 0.1 * vmax * 0.5 * 1.1);
  RunFor(r, 4.0);
  EXPECT_NEAR(Angle(r, "LShoulderPitch"), 0.0, 0.03);
}

// One motor drives both hip yaw-pitch joints: a command to either moves both, and
// LHipYawPitch wins when both are named.
TEST(LiveRobot, HipYawPitchJointsMoveTogether) {
  LiveRobot r(WholeNao(), {});
  r.SetAngles({"RHipYawPitch"}, {-0.2}, 1.0);
  RunFor(r, 0.5);
  EXPECT_NEAR(Angle(r, "LHipYawPitch"), -0.2, 0.02);
  EXPECT_NEAR(Angle(r, "RHipYawPitch"), -0.2, 0.02);
  r.SetAngles({"RHipYawPitch", "LHipYawPitch"}, {-0.3, -0.1}, 1.0);
  RunFor(r, 0.5);
  EXPECT_NEAR(Angle(r, "RHipYawPitch"), -0.1, 0.02);
}

// Bad commands are refused with the reason, and change nothing.
TEST(LiveRobot, RefusesBadCommandsAndKeepsTheLastValidOne) {
  LiveRobot r(WholeNao(), {});
  r.SetAngles({"LShoulderPitch"}, {1.0}, 0.5);
  RunFor(r, 0.1);
  const auto before = r.targets_rad();
  ExpectRefused(
      [&] {
        r.SetAngles({"LShoulderPitch", "Elbow"}, {0.0, 0.0}, 1.0);
      },
      "unknown joint \"Elbow\"");
  ExpectRefused([&] { r.SetAngles({"LShoulderPitch"}, {NAN}, 1.0); }, "not a finite number");
  ExpectRefused([&] { r.SetAngles({"LShoulderPitch"}, {3.0}, 1.0); }, "outside its limits");
  ExpectRefused(
      [&] {
        r.SetAngles({"LShoulderPitch", "HeadYaw"}, {0.0}, 1.0);
      },
      "2 names but 1 angles");
  ExpectRefused([&] { r.SetAngles({"LShoulderPitch"}, {0.0}, 0.0); }, "fraction of maximum speed");
  ExpectRefused([&] { r.SetAngles({"HeadYaw", "HeadYaw"}, {0.0, 0.1}, 1.0); }, "named twice");
  ExpectRefused([&] { r.CommandHead(HeadMode::kPosition, 0.0, 1.0); }, "HeadPitch");
  ExpectRefused([&] { r.CommandHead(HeadMode::kVelocity, 100.0, 0.0); }, "above its limit");
  gait::Genome bad = GenomeFile("walking.json");
  bad.frequency_hz = -1.0;
  ExpectRefused([&] { r.StartGait(bad); }, "gait command");
  EXPECT_EQ(r.targets_rad(), before);
  EXPECT_FALSE(r.walking());
  r.StartGait(GenomeFile("walking.json"));
  ExpectRefused([&] { r.SetAngles({"LKneePitch"}, {0.5}, 1.0); }, "running gait");
  r.SetAngles({"RShoulderPitch"}, {1.0}, 1.0);  // the arms stay free while it walks
  RunFor(r, 1.0);
  EXPECT_NEAR(Angle(r, "LShoulderPitch"), 1.0, 0.03);
}

// A gait started on the live robot walks as the same genome does in a trial: the same
// physics, the same blend from the neutral posture, the trial's settle time before it.
TEST(LiveRobot, GaitWalksAsTheSameGenomeDoesInATrial) {
  const gait::Genome g = GenomeFile("walking.json");
  sim::TrialOptions t;
  t.duration_s = 5.0;
  static const auto legs = sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath());
  const sim::TrialResult trial = sim::EvaluateGait(*legs, g, t);
  ASSERT_FALSE(trial.indicators.fell);
  ASSERT_GT(trial.indicators.distance_m, 0.15);

  LiveRobot r(WholeNao(), {});
  RunFor(r, t.settle_s);
  const Eigen::Vector3d start = r.TorsoPose().translation();
  r.StartGait(g);
  EXPECT_TRUE(r.walking());
  RunFor(r, t.duration_s);
  const double forward = r.TorsoPose().translation().x() - start.x();
  EXPECT_NEAR(forward, trial.indicators.distance_m, 0.15 * trial.indicators.distance_m);
  r.StopGait();
  RunFor(r, 1.0);
  EXPECT_GT(r.TorsoPose().translation().z(), 0.28);
}

// Standing, the eight foot pressure sensors read the robot's weight, shared between the feet,
// each within its 0-25 N.
TEST(LiveRobot, FootPressureSensorsReadTheWeight) {
  LiveOptions dc;
  dc.servo.model = sim::ServoModel::kNaoDc;
  dc.servo.transport_delay_s = 0.01;
  for (const LiveOptions& options : {LiveOptions{}, dc}) {
    LiveRobot r(WholeNao(), options);
    RunFor(r, 1.0);
    // The mean over half a second: the motor boards' loops through the gears' play keep the
    // standing robot trembling, so one tick's contact forces are not its weight.
    double left = 0.0, right = 0.0;
    const int ticks = 50;
    for (int t = 0; t < ticks; ++t) {
      r.Tick();
      const sim::FsrReading& f = r.Fsr();
      for (std::size_t k = 0; k < 4; ++k) {
        left += f.left_n[k] / ticks;
        right += f.right_n[k] / ticks;
        EXPECT_LE(f.left_n[k], sim::kFsrMaxN);
        EXPECT_LE(f.right_n[k], sim::kFsrMaxN);
      }
    }
    const double weight = WholeNao()->total_mass_kg() * 9.81;
    EXPECT_NEAR(left + right, weight, 0.1 * weight) << left << " " << right;
    EXPECT_NEAR(left / (left + right), 0.5, 0.15);
  }
}

// The committed feedback gait on the Nao's motors (config/physics/nao-dc.json): the live robot
// runs its controller on its own noisy, delayed inertial unit and walks forwards, upright, as the
// trial of the same gait does.
TEST(LiveRobot, WalksTheFeedbackGaitOnTheNaosMotors) {
  const gait::Genome g = GenomeFile("champion.json");
  ASSERT_TRUE(gait::ClosedLoop(g));
  LiveOptions o;
  o.servo.model = sim::ServoModel::kNaoDc;
  o.servo.transport_delay_s = 0.01;
  sim::TrialOptions t;
  t.servo = o.servo;
  t.duration_s = 5.0;
  static const auto legs = sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath());
  const sim::TrialResult trial = sim::EvaluateGait(*legs, g, t);
  ASSERT_FALSE(trial.indicators.fell);

  LiveRobot r(WholeNao(), o);
  RunFor(r, t.settle_s);
  const Eigen::Vector3d start = r.TorsoPose().translation();
  r.StartGait(g);
  RunFor(r, t.duration_s);
  const double forward = r.TorsoPose().translation().x() - start.x();
  EXPECT_GT(forward, 0.5 * trial.indicators.distance_m);
  EXPECT_GT(r.TorsoPose().translation().z(), 0.25);
  EXPECT_GT(std::fabs(r.Imu().angular_velocity_rad_per_s.norm()), 0.0);  // it reads a live gyrometer
}

// The same commands at the same ticks give bit-identical states; Reset stands the robot at the
// origin again without rewinding time.
TEST(LiveRobot, DeterministicAndResettable) {
  auto session = [](LiveRobot& r) {
    r.CommandHead(HeadMode::kVelocity, 0.3, -0.1);
    RunFor(r, 0.3);
    r.StartGait(GenomeFile("walking.json"));
    RunFor(r, 1.5);
    r.SetAngles({"LShoulderPitch", "RElbowRoll"}, {0.5, 1.0}, 0.3);
    RunFor(r, 0.5);
  };
  LiveRobot a(WholeNao(), {}), b(WholeNao(), {});
  session(a);
  session(b);
  EXPECT_EQ(a.Joints().position_rad, b.Joints().position_rad);
  EXPECT_EQ(a.Joints().velocity_rad_per_s, b.Joints().velocity_rad_per_s);
  EXPECT_EQ(a.TorsoPose().matrix(), b.TorsoPose().matrix());
  EXPECT_GT(a.TorsoPose().translation().x(), 0.02);

  const double t = a.time_s();
  a.Reset();
  EXPECT_DOUBLE_EQ(a.time_s(), t);
  EXPECT_FALSE(a.walking());
  EXPECT_LT(a.TorsoPose().translation().head<2>().norm(), 1e-6);
  LiveRobot fresh(WholeNao(), {});
  EXPECT_EQ(a.Joints().position_rad, fresh.Joints().position_rad);
}

TEST(LiveRobot, NeedsTheWholeBodyModel) {
  const auto legs = sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath());
  ExpectRefused([&] { LiveRobot r(legs, {}); }, "whole body");
}

}  // namespace
}  // namespace evogait::live
