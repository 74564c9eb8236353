# One test executable per library; one test file per source file.
function(evogait_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  evogait_target_defaults(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
    "EVOGAIT_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};EVOGAIT_SOURCE_DIR=${EVOGAIT_SOURCE_DIR}")
endfunction()

add_subdirectory(common)
add_subdirectory(robot)
add_subdirectory(gait)
add_subdirectory(sim)
add_subdirectory(evolve)
add_subdirectory(store)
add_subdirectory(experiment)
add_subdirectory(services)
