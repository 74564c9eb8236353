// The MuJoCo engine on the real Nao model: built from the same SimModel as the Bullet world,
// standing, holding its servos, deterministic, and running the same trial timeline.
#include "evogait/engines/mujoco_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "evogait/engines/trial.h"
#include "sim_test_util.h"

namespace evogait::mujoco {
namespace {

using sim::EngineKind;

sim::TrialOptions MujocoOptions(double duration_s) {
  sim::TrialOptions o;
  o.engine = EngineKind::kMujoco;
  o.duration_s = duration_s;
  return o;
}

}  // namespace

// Every body of the MuJoCo model has the SimModel body's mass, and the total is the URDF's.
TEST(MujocoWorld, MassesEqualTheUrdfs) {
  const auto& model = *::Nao();
  const auto masses = MujocoBodyMasses(model);
  ASSERT_EQ(masses.size(), model.tree().bodies.size());
  double total = 0.0;
  for (std::size_t i = 0; i < masses.size(); ++i) {
    EXPECT_NEAR(masses[i], model.tree().bodies[i].inertial.mass_kg, 1e-9 * model.tree().bodies[i].inertial.mass_kg)
        << model.tree().bodies[i].name;
    total += masses[i];
  }
  EXPECT_NEAR(total, model.robot().TotalMassKg(), 1e-9 * total);
  EXPECT_NEAR(total, 5.30535, 1e-4);  // the V5 URDF's documented total
}

// The MJCF has one hinge and one torque motor per actuated body, a free base, two soles.
TEST(MujocoWorld, ModelHasTheSameJointsAndSoles) {
  const auto xml = MujocoModelXml(*::Nao());
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto p = xml.find(what); p != std::string::npos; p = xml.find(what, p + 1)) ++n;
    return n;
  };
  const std::size_t actuated = ::Nao()->tree().bodies.size() - 1;
  EXPECT_EQ(count("type=\"hinge\""), actuated);
  EXPECT_EQ(count("<motor "), actuated);
  EXPECT_EQ(count("<freejoint"), 1u);
  EXPECT_EQ(count("name=\"sole"), 2u);
}

// The standing posture stands in MuJoCo: 5 s, no fall, the torso within a centimetre of where
// it started and upright within two degrees.
TEST(MujocoWorld, StandingPostureStands) {
  const auto r = sim::EvaluateGait(*::Nao(), ::GenomeFile("standing.json"), MujocoOptions(5.0));
  EXPECT_FALSE(r.fell_during_settle);
  EXPECT_FALSE(r.indicators.fell);
  EXPECT_LT(std::fabs(r.indicators.distance_m), 0.01);
  EXPECT_LT(r.indicators.lateral_deviation_m, 0.01);
  EXPECT_LT(r.indicators.max_tilt_deg, 2.0);
  EXPECT_GT(r.indicators.min_torso_height_m, 0.3);
}

// The servos hold the posture: after settling, every actuated joint is within half a degree of
// its target.
TEST(MujocoWorld, ServosHoldTheirTargets) {
  sim::PhysicsOptions physics;
  sim::ServoOptions servo;
  auto world = MakeMujocoWorld(*::Nao(), physics, servo);
  const auto posture = gait::NeutralPosture();
  world->Place(posture);
  EXPECT_NEAR(world->LowestSoleCornerZ(), 0.0, 1e-9);
  for (int i = 0; i < 1000; ++i) world->Step();
  EXPECT_NEAR(world->time_s(), 2.0, 1e-9);
  const auto q = world->JointAngles();
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
    if (::Nao()->body_of_leg_joint()[j] < 0) continue;
    EXPECT_NEAR(q[j], posture[j], 0.5 * M_PI / 180.0) << gait::LegJointName(static_cast<gait::LegJoint>(j));
  }
}

// The servo's response time: at the default step, one step's worth (0, the law before) and the
// default 2 ms are the same servo, to the bit; four steps' worth makes a different (softer) one.
TEST(MujocoWorld, AResponseTimeOfOneStepIsTheOneStepLaw) {
  sim::PhysicsOptions physics;
  auto run = [&](double response_s) {
    sim::ServoOptions servo;
    servo.velocity_response_s = response_s;
    auto world = MakeMujocoWorld(*::Nao(), physics, servo);
    world->Place(gait::NeutralPosture());
    for (int i = 0; i < 200; ++i) world->Step();
    return world->JointAngles();
  };
  const auto base = run(0.0);
  EXPECT_EQ(run(physics.time_step_s), base);
  EXPECT_NE(run(4 * physics.time_step_s), base);
}

// The same genome and options give bit-identical indicators in MuJoCo.
TEST(MujocoWorld, Deterministic) {
  const auto g = ::GenomeFile("walking.json");
  const auto a = sim::EvaluateGait(*::Nao(), g, MujocoOptions(2.0));
  const auto b = sim::EvaluateGait(*::Nao(), g, MujocoOptions(2.0));
  EXPECT_EQ(std::memcmp(&a.indicators.distance_m, &b.indicators.distance_m, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.indicators.accumulated_deviation_m, &b.indicators.accumulated_deviation_m, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.indicators.foot_slip_mps, &b.indicators.foot_slip_mps, sizeof(double)), 0);
  EXPECT_EQ(a.physics_steps, b.physics_steps);
}

}  // namespace evogait::mujoco
