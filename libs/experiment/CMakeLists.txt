add_library(evogait_experiment
  src/experiment_config.cpp
  src/evaluator.cpp
  src/runner.cpp
)
target_include_directories(evogait_experiment PUBLIC include)
target_link_libraries(evogait_experiment PUBLIC evogait_evolve evogait_sim evogait_store Threads::Threads)
evogait_target_defaults(evogait_experiment)
