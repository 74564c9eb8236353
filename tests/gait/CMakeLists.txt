evogait_add_test(gait_tests SOURCES genome_test.cpp cpg_test.cpp controller_test.cpp LIBS evogait_gait)
