# Experiments: configuration, the runner (replay/resume) and the Evaluator interface. Runs no
# physics (libs/local_evaluator does).
add_library(evogait_experiment
  src/dispatch_order.cpp
  src/crosscheck.cpp
  src/evaluator.cpp
  src/experiment_config.cpp
  src/schema.cpp
  src/runner.cpp
)
target_include_directories(evogait_experiment PUBLIC include)
target_link_libraries(evogait_experiment PUBLIC evogait_evolve evogait_sim_core evogait_store Threads::Threads)
evogait_target_defaults(evogait_experiment)
