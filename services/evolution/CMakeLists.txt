add_executable(evogait-evolve evolve_main.cpp)
target_link_libraries(evogait-evolve PRIVATE evogait_experiment CLI11::CLI11)
evogait_target_defaults(evogait-evolve)

add_library(evogait_dispatcher dispatcher.cpp)
target_include_directories(evogait_dispatcher PUBLIC .)
evogait_target_defaults(evogait_dispatcher)

add_executable(evogait-evolution evolution_main.cpp evolution_app.cpp)
target_link_libraries(evogait-evolution PRIVATE evogait_dispatcher evogait_dds evogait_service CLI11::CLI11)
evogait_target_defaults(evogait-evolution)
