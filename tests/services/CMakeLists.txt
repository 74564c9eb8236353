evogait_add_test(sim_cli_tests SOURCES sim_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(sim_cli_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(sim_cli_tests evogait-sim)

evogait_add_test(evolve_cli_tests SOURCES evolve_cli_test.cpp LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(evolve_cli_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(evolve_cli_tests evogait-evolve evogait-sim)

evogait_add_test(distributed_tests SOURCES distributed_test.cpp LIBS evogait_local_evaluator PkgConfig::HTTPLIB)
target_compile_definitions(distributed_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(distributed_tests evogait-evolution evogait-simulator evogait-gateway)

evogait_add_test(dds_failure_tests SOURCES dds_failure_test.cpp LIBS evogait_dds evogait_experiment PkgConfig::HTTPLIB)
target_compile_definitions(dds_failure_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(dds_failure_tests evogait-evolution evogait-simulator evogait-gateway)

evogait_add_test(layering_tests SOURCES layering_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(layering_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(layering_tests evogait-simulator evogait-gateway evogait-evolution)
# GCC 12's false -Wrestrict inside std::string's operator+ (GCC bug 105329), as in tests/gateway.
set_source_files_properties(distributed_test.cpp durability_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)

evogait_add_test(robot_service_tests SOURCES robot_test.cpp LIBS evogait_dds evogait_ros2_msgs evogait_engines)
target_compile_definitions(robot_service_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(robot_service_tests evogait-robot evogait-nao-client)

evogait_add_test(durability_tests SOURCES durability_test.cpp LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(durability_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(durability_tests evogait-evolve evogait-db evogait-gateway evogait-evolution)

# The installed tree and the .deb (cmake/install.cmake): they take the programs as built.
evogait_add_test(install_tests SOURCES install_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(install_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}"
                                                 EVOGAIT_BUILD_DIR_FOR_TESTS="${CMAKE_BINARY_DIR}")
add_dependencies(install_tests evogait-sim evogait-evolve evogait-db evogait-gateway evogait-evolution
                 evogait-simulator evogait-robot evogait-nao-client)

evogait_add_test(python_client_tests SOURCES python_client_test.cpp LIBS evogait_store)
target_compile_definitions(python_client_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
add_dependencies(python_client_tests evogait-evolution evogait-simulator evogait-gateway)
