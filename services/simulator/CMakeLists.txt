add_executable(evogait-sim sim_main.cpp)
target_link_libraries(evogait-sim PRIVATE evogait_experiment CLI11::CLI11)
evogait_target_defaults(evogait-sim)

add_executable(evogait-simulator simulator_main.cpp worker_app.cpp)
target_link_libraries(evogait-simulator PRIVATE evogait_dds evogait_service CLI11::CLI11)
evogait_target_defaults(evogait-simulator)
