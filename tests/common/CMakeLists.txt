evogait_add_test(common_tests SOURCES error_test.cpp json_fields_test.cpp thread_pool_test.cpp LIBS evogait_common)
