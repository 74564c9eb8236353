add_executable(evogait-evolve evolve_main.cpp)
target_link_libraries(evogait-evolve PRIVATE evogait_experiment CLI11::CLI11)
evogait_target_defaults(evogait-evolve)
