# A writer in a process of its own, for the test that the writer filters.
add_executable(worker_filter_writer remote_writer_main.cpp)
target_link_libraries(worker_filter_writer PRIVATE evogait_dds)
evogait_target_defaults(worker_filter_writer)
set_target_properties(worker_filter_writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

evogait_add_test(dds_tests SOURCES worker_filter_test.cpp convert_test.cpp sample_test.cpp fields_cdr_test.cpp LIBS evogait_dds)
evogait_add_test(dispatcher_tests SOURCES dispatcher_test.cpp LIBS evogait_dispatcher)
target_compile_definitions(dds_tests PRIVATE EVOGAIT_SOURCE_DIR_FOR_TESTS="${EVOGAIT_SOURCE_DIR}"
                                             WORKER_FILTER_WRITER="$<TARGET_FILE:worker_filter_writer>")
add_dependencies(dds_tests worker_filter_writer)
