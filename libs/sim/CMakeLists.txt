# Two targets, so that what runs no physics links no physics engine:
#   evogait_sim_core: the engine-neutral description of a trial and its outcome (options,
#     indicators and their table, fitness, robust conditions, JSON forms), the robot as the
#     trials simulate it, the servo law, the Engine interface and the trial timeline. No engine.
#   evogait_sim: the engines behind the interface (Bullet here, MuJoCo in libs/mujoco) and the
#     trials and robust evaluations that run on them.
add_library(evogait_sim_core
  src/options.cpp
  src/indicators.cpp
  src/indicator_table.cpp
  src/fitness.cpp
  src/conditions.cpp
  src/trial_json.cpp
  src/sim_model.cpp
  src/servo.cpp
  src/engine.cpp
  src/trial_loop.cpp
  src/agreement.cpp
)
target_include_directories(evogait_sim_core PUBLIC include)
target_link_libraries(evogait_sim_core PUBLIC evogait_gait evogait_robot)
evogait_target_defaults(evogait_sim_core)

add_library(evogait_sim
  src/physics_world.cpp
  src/trial.cpp
  src/robust.cpp
  src/crosscheck.cpp
)
target_link_libraries(evogait_sim PUBLIC evogait_sim_core PRIVATE evogait_bullet evogait_mujoco)
evogait_target_defaults(evogait_sim)
