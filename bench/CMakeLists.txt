find_package(benchmark REQUIRED)
add_executable(trial_bench trial_bench.cpp)
target_link_libraries(trial_bench PRIVATE evogait_sim benchmark::benchmark)
evogait_target_defaults(trial_bench)

add_executable(learning_bench learning_bench.cpp)
target_link_libraries(learning_bench PRIVATE evogait_local_evaluator CLI11::CLI11)
evogait_target_defaults(learning_bench)

find_package(PkgConfig REQUIRED)
add_executable(system_bench system_bench.cpp)
target_link_libraries(system_bench PRIVATE evogait_local_evaluator CLI11::CLI11 PkgConfig::HTTPLIB SQLite::SQLite3)
target_compile_definitions(system_bench PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(system_bench evogait-evolution evogait-simulator evogait-gateway)
evogait_target_defaults(system_bench)

add_executable(speed_bench speed_bench.cpp)
target_link_libraries(speed_bench PRIVATE evogait_sim CLI11::CLI11)
evogait_target_defaults(speed_bench)

add_executable(store_bench store_bench.cpp)
target_link_libraries(store_bench PRIVATE evogait_store CLI11::CLI11)
evogait_target_defaults(store_bench)
