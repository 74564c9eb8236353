add_executable(evogait-sim sim_main.cpp)
target_link_libraries(evogait-sim PRIVATE evogait_experiment CLI11::CLI11)
evogait_target_defaults(evogait-sim)
