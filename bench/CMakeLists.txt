# One executable per benchmark; each prints figures, none asserts on speed.
# The benchmarks read the checkout's models and configuration by path (they are not installed).
add_compile_definitions(EVOGAIT_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                        EVOGAIT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
function(evogait_add_bench name)
  cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${B_LIBS})
  evogait_target_defaults(${name})
endfunction()

find_package(benchmark REQUIRED)
evogait_add_bench(trial_bench LIBS evogait_engines evogait_engine_bullet benchmark::benchmark)
evogait_add_bench(speed_bench LIBS evogait_engines CLI11::CLI11)
evogait_add_bench(step_response LIBS evogait_engines CLI11::CLI11)
evogait_add_bench(learning_bench LIBS evogait_local_evaluator CLI11::CLI11)
evogait_add_bench(store_bench LIBS evogait_store CLI11::CLI11)

find_package(PkgConfig REQUIRED)
evogait_add_bench(system_bench LIBS evogait_local_evaluator CLI11::CLI11 PkgConfig::HTTPLIB SQLite::SQLite3)
target_compile_definitions(system_bench PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(system_bench evogait-evolution evogait-simulator evogait-gateway)
