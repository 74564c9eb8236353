evogait_add_test(experiment_tests
  SOURCES crosscheck_test.cpp dispatch_order_test.cpp evaluator_test.cpp experiment_config_test.cpp runner_test.cpp
          schema_test.cpp
  LIBS evogait_local_evaluator SQLite::SQLite3)
target_include_directories(experiment_tests PRIVATE ${EVOGAIT_SOURCE_DIR}/tests/store ${EVOGAIT_SOURCE_DIR}/tests/sim)
target_compile_definitions(experiment_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
