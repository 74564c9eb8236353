evogait_add_test(live_tests SOURCES live_robot_test.cpp LIBS evogait_live)
