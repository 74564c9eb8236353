# Command-line tools that keep state in a database file (they are not stateless services):
#   evogait-sim     one trial, validation, benchmarks, export for a real Nao; exact replay of a
#                   stored evaluation
#   evogait-evolve  a whole experiment in one process
add_executable(evogait-sim sim_main.cpp)
target_link_libraries(evogait-sim PRIVATE evogait_local_evaluator evogait_export evogait_service)
evogait_target_defaults(evogait-sim)

add_executable(evogait-evolve evolve_main.cpp)
target_link_libraries(evogait-evolve PRIVATE evogait_local_evaluator evogait_service)
evogait_target_defaults(evogait-evolve)
