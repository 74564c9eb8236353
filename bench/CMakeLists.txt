find_package(benchmark REQUIRED)
add_executable(trial_bench trial_bench.cpp)
target_link_libraries(trial_bench PRIVATE evogait_sim benchmark::benchmark)
evogait_target_defaults(trial_bench)

add_executable(learning_bench learning_bench.cpp)
target_link_libraries(learning_bench PRIVATE evogait_experiment CLI11::CLI11)
evogait_target_defaults(learning_bench)
