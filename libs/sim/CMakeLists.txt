add_library(evogait_sim
  src/options.cpp
  src/indicators.cpp
  src/fitness.cpp
  src/sim_model.cpp
  src/physics_world.cpp
  src/trial.cpp
  src/trial_json.cpp
  src/robust.cpp
)
target_include_directories(evogait_sim PUBLIC include)
target_link_libraries(evogait_sim PUBLIC evogait_gait evogait_robot PRIVATE evogait_bullet)
evogait_target_defaults(evogait_sim)
