evogait_add_test(gateway_tests
  SOURCES local_farm_test.cpp api_test.cpp
  LIBS evogait_gateway PkgConfig::HTTPLIB SQLite::SQLite3)
target_include_directories(gateway_tests PRIVATE ${EVOGAIT_SOURCE_DIR}/tests/store)
