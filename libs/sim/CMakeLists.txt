# evogait_sim_core: the engine-neutral description of a trial and its outcome (options,
# indicators and their table, fitness, robust conditions, JSON forms), the robot as the trials
# simulate it, the servo law, the Engine interface and the trial timeline. No engine: the
# engines, their factory and the trials that run on them are libs/engines.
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
  src/job.cpp
  src/delayed_engine.cpp
  src/sensors.cpp
)
target_include_directories(evogait_sim_core PUBLIC include)
target_link_libraries(evogait_sim_core PUBLIC evogait_gait evogait_robot)
evogait_target_defaults(evogait_sim_core)
