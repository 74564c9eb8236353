evogait_add_test(mujoco_tests SOURCES mujoco_world_test.cpp LIBS evogait_mujoco evogait_sim)
target_include_directories(mujoco_tests PRIVATE ${EVOGAIT_SOURCE_DIR}/tests/sim)
