#include "evogait/sim/trial.h"

#include "evogait/mujoco/mujoco_world.h"
#include "evogait/sim/physics_world.h"
#include "evogait/sim/trial_loop.h"

namespace evogait::sim {

std::unique_ptr<Engine> MakeEngine(EngineKind kind, const SimModel& model, const PhysicsOptions& physics,
                                   const ServoOptions& servo) {
  if (kind == EngineKind::kMujoco) return mujoco::MakeMujocoWorld(model, physics, servo);
  return std::make_unique<PhysicsWorld>(model, physics, servo);
}

TrialResult EvaluateGait(const SimModel& model, const gait::Genome& genome, const TrialOptions& options,
                         Trajectory* record) {
  Validate(options);
  auto engine = MakeEngine(options.engine, model, options.physics, options.servo);
  return RunTrial(*engine, genome, options, record);
}

}  // namespace evogait::sim
