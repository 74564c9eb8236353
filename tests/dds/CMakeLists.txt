evogait_add_test(dds_tests SOURCES worker_filter_test.cpp LIBS evogait_dds)
target_compile_definitions(dds_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}")
