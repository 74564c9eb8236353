# One test executable per library; one test file per source file.
# The tests read the checkout's models and configuration by path (they are not installed).
add_compile_definitions(EVOGAIT_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                        EVOGAIT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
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
add_subdirectory(engines)
add_subdirectory(evolve)
add_subdirectory(store)
add_subdirectory(experiment)
add_subdirectory(local_evaluator)
add_subdirectory(export)
add_subdirectory(live)
add_subdirectory(render)
add_subdirectory(gateway)
add_subdirectory(dds)
add_subdirectory(services)
add_subdirectory(third_party)

# The docs: every relative link resolves, and the generated reference pages are what the code
# and the programs give now (scripts/update-reference.sh writes them).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Docs.LinksResolve COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-doc-links.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME Docs.ReferenceIsCurrent COMMAND ${PROJECT_SOURCE_DIR}/scripts/update-reference.sh --check
         ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
