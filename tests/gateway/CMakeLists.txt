evogait_add_test(gateway_tests
  SOURCES local_farm_test.cpp api_test.cpp web_bundle_test.cpp query_test.cpp router_test.cpp
  LIBS evogait_gateway_local PkgConfig::HTTPLIB SQLite::SQLite3)
target_include_directories(gateway_tests PRIVATE ${EVOGAIT_SOURCE_DIR}/tests/store)
target_compile_definitions(gateway_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
# GCC 12 reports a false -Wrestrict inside std::string's operator+ once enough is inlined
# (GCC bug 105329); it is not in our code.
set_source_files_properties(api_test.cpp web_bundle_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)
