# Two targets, so that what runs no physics links no physics engine:
#   evogait_sim_core: the engine-neutral description of a trial and its outcome (options,
#     indicators and their table, fitness, robust conditions, JSON forms). Pure, no Bullet.
#   evogait_sim: the Bullet world, servos and trials built on it.
add_library(evogait_sim_core
  src/options.cpp
  src/indicators.cpp
  src/indicator_table.cpp
  src/fitness.cpp
  src/conditions.cpp
  src/trial_json.cpp
)
target_include_directories(evogait_sim_core PUBLIC include)
target_link_libraries(evogait_sim_core PUBLIC evogait_gait)
evogait_target_defaults(evogait_sim_core)

add_library(evogait_sim
  src/sim_model.cpp
  src/physics_world.cpp
  src/trial.cpp
  src/robust.cpp
)
target_link_libraries(evogait_sim PUBLIC evogait_sim_core evogait_robot PRIVATE evogait_bullet)
evogait_target_defaults(evogait_sim)
