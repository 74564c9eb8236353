# The physics engines behind sim::Engine (libs/sim/include/evogait/sim/engine.h), and above them
# the factory and the trials that run on them:
#   evogait_engine_bullet  (bullet/)  the Bullet world; Bullet stays behind it
#   evogait_engine_mujoco  (mujoco/)  the MuJoCo world
#   evogait_engines        the factory (make_engine.h), trials (trial.h), robust evaluations
#                          (robust.h) and the one way a job runs (run_job.h); the only target
#                          that links both engines
# libs/sim knows neither engine: its targets have no engine's include path, and
# tests/services/layering_test.cpp fails if any of its files includes an engine's header.
add_subdirectory(bullet)
add_subdirectory(mujoco)

add_library(evogait_engines
  src/make_engine.cpp
  src/run_job.cpp
  src/trial.cpp
  src/robust.cpp
)
target_include_directories(evogait_engines PUBLIC include)
target_link_libraries(evogait_engines PUBLIC evogait_sim_core PRIVATE evogait_engine_bullet evogait_engine_mujoco)
evogait_target_defaults(evogait_engines)
